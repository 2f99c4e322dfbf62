// The atomic writer, output checks and the signal-time cleanup of temporary files
// (see files.hpp).
#include "common/files.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <climits>
#include <csignal>
#include <filesystem>
#include <random>

namespace quasar {
namespace temp_files {
namespace {

constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
// 0 free, 1 being filled or cleared, 2 holds a path the handler may unlink.
struct Slot {
  std::atomic<int> state{0};
  char path[kPathMax];
};
std::array<Slot, kSlots> g_slots;  // see files.hpp for why this is global

extern "C" void on_fatal_signal(int sig) {
  unlink_all();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

int add(const char* path) noexcept {
  const std::size_t n = std::strlen(path);
  if (n >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int free_state = 0;
    if (!g_slots[i].state.compare_exchange_strong(free_state, 1)) continue;
    std::memcpy(g_slots[i].path, path, n + 1);
    g_slots[i].state.store(2);
    return i;
  }
  return -1;
}

void remove(int slot) noexcept {
  if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(0);
}

void unlink_all() noexcept {
  for (auto& s : g_slots)
    if (s.state.load() == 2) ::unlink(s.path);
}

void install_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) {
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace temp_files

namespace {

std::string random_suffix() {
  unsigned char b[8];
  if (::getrandom(b, sizeof b, 0) != static_cast<ssize_t>(sizeof b)) {
    std::random_device rd;
    for (auto& x : b) x = static_cast<unsigned char>(rd());
  }
  static const char* const hex = "0123456789abcdef";
  std::string s;
  for (unsigned char x : b) {
    s += hex[x >> 4];
    s += hex[x & 15];
  }
  return s;
}

/// The folder of `path` ("." for a bare file name).
std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? std::string(".") : parent;
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void check_output_writable(const std::string& path, const std::string& option) {
  check_output_path(path, option);
  const std::string dir = folder_of(path);
  struct stat st {};
  const std::string head = option + ": cannot write '" + path + "': ";
  if (::stat(dir.c_str(), &st) != 0)
    throw Error(ErrorKind::io, head + "folder '" + dir + "': " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw Error(ErrorKind::io, head + "'" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw Error(ErrorKind::io, head + "folder '" + dir + "': " + std::strerror(errno));
}

void write_file_atomic(const std::string& path, const std::string& text) {
  check_output_path(path, "output");
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string dir = folder_of(path);
  auto fail = [&](const std::string& why) {
    throw Error(ErrorKind::io, "cannot write '" + path + "': " + why);
  };
  std::string tmp;
  int fd = -1, slot = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = dir + "/" + name + ".tmp-" + random_suffix();
    // Listed before it exists, so that no signal can leave it unlisted; unlinking an absent
    // file is harmless.
    slot = temp_files::add(tmp.c_str());
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int err = errno;
      temp_files::remove(slot);
      if (err != EEXIST) fail(std::strerror(err));
    }
  }
  if (fd < 0) fail("no free temporary file name after 100 attempts");
  auto abandon = [&](const std::string& why) {
    ::close(fd);
    ::unlink(tmp.c_str());
    temp_files::remove(slot);
    fail(why);
  };
  if (!write_all(fd, text)) abandon(std::strerror(errno));
  if (::fsync(fd) != 0) abandon(std::strerror(errno));
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    temp_files::remove(slot);
    fail(std::strerror(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    temp_files::remove(slot);
    fail(std::strerror(err));
  }
  temp_files::remove(slot);
  // The rename itself is durable once the folder is synced (best effort: some file systems
  // refuse fsync on a folder).
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void check_distinct_files(const std::vector<NamedPath>& outputs,
                          const std::vector<NamedPath>& inputs) {
  namespace fs = std::filesystem;
  struct Key {
    bool exists;
    dev_t dev;
    ino_t ino;
    std::string norm;
  };
  auto key_of = [](const std::string& p) {
    struct stat st {};
    const bool exists = ::stat(p.c_str(), &st) == 0;
    std::error_code ec;
    fs::path abs = fs::absolute(p, ec);
    if (ec) abs = p;
    fs::path norm = fs::weakly_canonical(abs, ec);
    if (ec) norm = abs;
    return Key{exists, exists ? st.st_dev : 0, exists ? st.st_ino : 0,
               norm.lexically_normal().string()};
  };
  auto same = [](const Key& a, const Key& b) {
    return (a.exists && b.exists && a.dev == b.dev && a.ino == b.ino) || a.norm == b.norm;
  };
  std::vector<std::pair<Key, const NamedPath*>> seen;
  auto visit = [&](const NamedPath& np, bool output) {
    if (np.first.empty() || np.first == "-") return;
    const Key k = key_of(np.first);
    for (const auto& [other, who] : seen)
      if (same(k, other))
        throw Error(
            ErrorKind::usage,
            np.second + " '" + np.first + "' is the same file as " + who->second + " '" +
                who->first + "'" +
                (output ? " (an output must not overwrite an input or another output)" : ""));
    seen.emplace_back(k, &np);
  };
  for (const auto& in : inputs) {
    // Inputs may repeat (a domain given twice); only clashes with outputs matter.
    if (in.first.empty() || in.first == "-") continue;
    seen.emplace_back(key_of(in.first), &in);
  }
  for (const auto& out : outputs) visit(out, true);
}

}  // namespace quasar
