// The one runner of the built binary (QUASAR_BINARY) for every test binary that runs it:
// exit code, stdout and stderr of one run, with each argument shell-quoted, and json_of to
// read a run's stdout as JSON (failing the test with its output otherwise).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace quasar::test {

struct Result {
  int code = -1;
  std::string out, err;
};

/// A path inside the source tree.
inline std::string src(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/" + rel;
}

/// `s` as one shell word.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

/// Runs `quasar <args_text>` through the shell (`args_text` is shell text, quoted by the
/// caller), stdin from `stdin_file` if given.
inline Result run_line(const std::string& args_text, const std::string& stdin_file = "") {
  static std::atomic<int> counter{0};
  const std::filesystem::path errf =
      std::filesystem::temp_directory_path() /
      ("quasar-run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".err");
  std::string cmd = quote(QUASAR_BINARY) + " " + args_text;
  if (!stdin_file.empty()) cmd += " <" + quote(stdin_file);
  cmd += " 2>" + quote(errf.string());
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(errf);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::filesystem::remove(errf);
  return r;
}

/// Runs quasar with `args` (each shell-quoted), stdin from `stdin_file` if given.
inline Result run(const std::vector<std::string>& args, const std::string& stdin_file = "") {
  std::string text;
  for (const auto& a : args) text += (text.empty() ? "" : " ") + quote(a);
  return run_line(text, stdin_file);
}

inline nlohmann::json json_of(const Result& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (...) {
    ADD_FAILURE() << "not JSON: " << r.out << "\nstderr: " << r.err;
    return {};
  }
}

}  // namespace quasar::test
