// A scratch folder for tests that write files, and reading a file back: one copy for every
// test binary (the e2e, io and play tests each had their own).
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace quasar::test {

/// A fresh folder under the system's temporary folder, removed with its contents at the end
/// of the scope. `tag` names the test file in the folder's name (quasar-TAG-PID-N).
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& tag = "test") {
    static std::atomic<int> n{0};
    path = std::filesystem::temp_directory_path() /
           ("quasar-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Writes `text` to the file `name` in the folder and returns its path.
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// The whole file (empty if it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace quasar::test
