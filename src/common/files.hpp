// Reading input files and checking output paths, with the OS's reason in every error.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace quasar {

/// The whole file. Error(io) located at the file, "<path>: cannot read <what>: <reason>", if
/// it cannot be opened or read, or "… is a directory" (a directory opens as an empty stream
/// on Linux), or is not a regular file (a device or FIFO); unlocated if the path is empty or
/// holds a NUL (from Python).
inline std::string read_text_file(const std::string& path, const std::string& what = "file") {
  if (path.empty()) throw Error(ErrorKind::io, "cannot read " + what + ": empty path");
  if (path.find('\0') != std::string::npos)
    throw Error(ErrorKind::io, "cannot read " + what + ": the path contains a NUL character");
  // The file is the error's location (the CLI's --json "file", Python's FileError.file).
  auto fail = [&](const std::string& why) {
    return Error(ErrorKind::io, SourceLoc{path, 0, 0}, "cannot read " + what + ": " + why);
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw fail(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw fail("is a directory");
  // /dev/zero would be read until memory runs out and a FIFO blocks forever: inputs are
  // regular files (symbolic links to them included), checked before any read.
  if (!S_ISREG(st.st_mode)) throw fail("not a regular file (a device, FIFO or socket)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw fail("read error");
  return ss.str();
}

/// An output path must be absent or a regular file (never a symlink, directory, device or
/// FIFO, which a rename would replace or a write would block on). Error(io) naming the
/// path and why, for `option` (e.g. "--strategy-out").
inline void check_output_path(const std::string& path, const std::string& option) {
  if (path.empty()) throw Error(ErrorKind::usage, option + ": empty file name");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw Error(ErrorKind::io, option + ": cannot use '" + path + "': " + std::strerror(errno));
  }
  const char* kind = S_ISDIR(st.st_mode)                          ? "is a directory"
                     : S_ISLNK(st.st_mode)                        ? "is a symbolic link"
                     : S_ISFIFO(st.st_mode)                       ? "is a FIFO"
                     : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "is a device"
                     : S_ISSOCK(st.st_mode)                       ? "is a socket"
                     : S_ISREG(st.st_mode)                        ? nullptr
                                                                  : "is not a regular file";
  if (kind)
    throw Error(ErrorKind::io, option + ": '" + path + "' " + kind +
                                   " (output files must be regular files or absent)");
}

/// check_output_path, and the folder that will hold the file exists, is a folder and can be
/// written (checked before any work, so that a long run or an interactive play does not end
/// in "cannot write"). Error(io) naming `option`.
void check_output_writable(const std::string& path, const std::string& option);

/// Writes text to path atomically: a new temporary file `<name>.tmp-<random>` in the
/// target's folder, created with O_CREAT|O_EXCL|O_NOFOLLOW (a planted file or symlink is
/// never opened; a clash draws another name), fsync'ed, then renamed over the target. The
/// pending temporary file is listed in the signal registry below while it exists, so a run
/// killed by SIGINT/SIGTERM/SIGXFSZ leaves nothing behind. check_output_path first.
/// Throws Error(io) naming the path and the OS's reason.
void write_file_atomic(const std::string& path, const std::string& text);

/// Outputs that are the same file as each other or as an input are refused: one helper for
/// every subcommand. Each entry is (path, what) — `what` names the option or input, e.g.
/// "--html" or "the problem file". Existing files are compared by device and inode (a hard
/// link or another spelling of the same path is caught); absent ones by their normalized
/// absolute path. Empty paths and "-" (stdout) are skipped. Error(usage) naming both.
using NamedPath = std::pair<std::string, std::string>;
void check_distinct_files(const std::vector<NamedPath>& outputs,
                          const std::vector<NamedPath>& inputs);

// The pending temporary files, for cleanup on a fatal signal. This is the one piece of
// global mutable state in the library: a signal handler receives no context, so the paths
// it must unlink have to live where it can find them. A fixed table of slots with atomic
// states, so both the writer and the handler stay async-signal-safe (no allocation, no lock).
namespace temp_files {

/// Lists a pending temporary file; returns its slot, or -1 (table full or path too long: the
/// file is then not cleaned up on a signal, and nothing else changes).
int add(const char* path) noexcept;
/// Removes a slot from the table (the file was renamed or unlinked).
void remove(int slot) noexcept;
/// Unlinks every listed file (async-signal-safe; what the handler calls).
void unlink_all() noexcept;
/// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGXFSZ that unlink the pending files
/// and then die by the same signal (the default action). For programs (the CLI), not for
/// library users, whose own handlers it would replace.
void install_signal_cleanup();

}  // namespace temp_files

}  // namespace quasar
