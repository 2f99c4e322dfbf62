// `quasar solve` on an explicit game file (quasar-game/1) and the report of the
// admissible objectives (game files and PDDL worlds alike).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "cli/solve_outputs.hpp"
#include "common/limits.hpp"
#include "io/pipeline.hpp"

namespace quasar::cli {

struct GameSolveArgs {
  std::string objective;  ///< empty = minmax
  std::optional<std::int64_t> budget;
  std::string reg_factor;
  bool json = false, verify = false;
  Deadline deadline;     ///< --timeout (cli/resources: apply_limits)
  bool refined = false;  ///< --ranking refined
};

/// Solves the game file at `path`; options of `app` that only apply to PDDL worlds are
/// usage errors. Exit: 0 a (winning / permissive) strategy, 2 none, 1 error.
int solve_game_file(const std::string& path, const GameSolveArgs& args, const CLI::App& app);

/// What `solve` asks of an admissible run on a PDDL world besides the report.
struct AdmissibleRunArgs {
  bool json = false, verify = false;
  OutputArgs out;     ///< --strategy-out files (through the strategy contract)
  PlayRequest plays;  ///< --rollout, --simulate
  std::string html;   ///< --html: the replay page of the rollout
};
/// Prints the result of a PDDL run with an admissible objective (counts only: the
/// positions of a product game are too many to list), writes its strategy files and replay
/// page, plays its rollouts. Exit as solve_game_file; 3 when the rollout is cut off.
int report_admissible_run(const io::RunResult& run, const AdmissibleRunArgs& args,
                          const Deadline& deadline);

}  // namespace quasar::cli
