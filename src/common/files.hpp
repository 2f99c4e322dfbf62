// Reading input files and checking output paths, with the OS's reason in every error.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace quasar {

/// The whole file. Error(io) "cannot read <what> '<path>': <reason>" if it cannot be opened
/// or read, or "… is a directory" (a directory opens as an empty stream on Linux), or is
/// not a regular file (a device or FIFO), or the path holds a NUL (from Python).
inline std::string read_text_file(const std::string& path, const std::string& what = "file") {
  const std::string head = "cannot read " + what + " '" + path + "': ";
  if (path.empty()) throw Error(ErrorKind::io, "cannot read " + what + ": empty path");
  if (path.find('\0') != std::string::npos)
    throw Error(ErrorKind::io, "cannot read " + what + ": the path contains a NUL character");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(ErrorKind::io, head + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw Error(ErrorKind::io, head + "is a directory");
  // /dev/zero would be read until memory runs out and a FIFO blocks forever: inputs are
  // regular files (symbolic links to them included), checked before any read.
  if (!S_ISREG(st.st_mode))
    throw Error(ErrorKind::io, head + "not a regular file (a device, FIFO or socket)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::io, head + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::io, head + "read error");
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

}  // namespace quasar
