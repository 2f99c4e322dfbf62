// Process resources (see resources.hpp).
#include "cli/resources.hpp"

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "common/error.hpp"

namespace quasar::cli {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRelative = true;
#else
constexpr bool kRelative = false;
#endif

/// Address space in use now (VmSize of /proc/self/status), in bytes; 0 if unknown.
std::uint64_t address_space_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}

}  // namespace

CLI::Validator integer_range(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::string want = "an integer from " + range + " is needed, got '" + text + "'";
        if (text.empty() || text.size() > 20) return want;
        std::uint64_t v = 0;
        for (char c : text) {
          if (c < '0' || c > '9') return want;
          if (__builtin_mul_overflow(v, 10, &v) || __builtin_add_overflow(v, c - '0', &v))
            return want;
        }
        return v < lo || v > hi ? want : "";
      },
      "INTEGER " + range);
}

void add_limit_options(CLI::App* app, LimitArgs& a, bool node_limit) {
  app->add_option("--timeout", a.timeout,
                  "Time limit in seconds for the whole run (a finite number > 0; above 1e9 = no "
                  "practical limit): beyond it quasar stops with \"time limit reached\" (exit 1)")
      ->type_name("SECONDS");
  app->add_option("--memory-limit", a.memory_limit_mb,
                  "Memory limit in MiB (address space): beyond it quasar stops with \"memory "
                  "limit reached\" (exit 1) and writes no output files")
      ->check(integer_range(1, std::uint64_t(1) << 40));
  if (node_limit)
    app->add_option("--node-limit", a.node_limit, "Decision-diagram node limit (symbolic engine)")
        ->check(integer_range(1, UINT64_MAX));
}

Deadline apply_limits(const LimitArgs& a, const CLI::App& app) {
  Deadline d;
  if (app.count("--timeout") > 0)
    d = Deadline::after_seconds(parse_timeout(a.timeout, "--timeout"));
  apply_memory_limit(a.memory_limit_mb);
  return d;
}

void apply_memory_limit(std::uint64_t mb) {
  if (mb == 0) return;
  if (mb > (std::uint64_t(1) << 40))
    throw Error(ErrorKind::usage, "--memory-limit: at most 2^40 MiB");
  const std::uint64_t in_use = address_space_bytes();
  std::uint64_t bytes = mb << 20;
  if (kRelative) bytes += in_use;
  if (!kRelative && in_use > bytes)
    throw Error(ErrorKind::usage, "--memory-limit " + std::to_string(mb) +
                                      ": quasar already uses " + std::to_string(in_use >> 20) +
                                      " MiB of address space");
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) != 0)
    throw Error(ErrorKind::usage, std::string("--memory-limit: ") + std::strerror(errno));
  if (rl.rlim_max != RLIM_INFINITY && bytes > rl.rlim_max) bytes = rl.rlim_max;
  rl.rlim_cur = bytes;
  if (setrlimit(RLIMIT_AS, &rl) != 0)
    throw Error(ErrorKind::usage, std::string("--memory-limit: ") + std::strerror(errno));
}

double peak_memory_mb() {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return double(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace quasar::cli
