// Running a helper program (Graphviz's dot) without a shell: an argument vector, the
// input on its stdin, its stdout captured, and a time limit after which it is killed.
#pragma once

#include <string>
#include <vector>

namespace quasar::cli {

struct ProgramRun {
  bool started = false;    ///< false: posix_spawn failed (`error` says why)
  bool timed_out = false;  ///< killed at the time limit
  int exit_code = -1;      ///< -1 when it did not exit normally
  std::string output;      ///< its stdout (its stderr goes to /dev/null)
  std::string error;
};

/// Runs argv[0] (a path; no PATH search, no shell) with `argv`, feeding `input` on stdin.
/// Kills it (SIGKILL) after `timeout_seconds` and waits for it on every path.
ProgramRun run_program(const std::vector<std::string>& argv, const std::string& input,
                       double timeout_seconds);

}  // namespace quasar::cli
