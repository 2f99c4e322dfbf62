// What `quasar solve` writes besides its report: strategy files (several, one per format)
// and the explanation of a lost game (the human's counter-strategy and a witness play).
// Kept out of cmd_solve.cpp so that the subcommand stays a list of steps.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "io/explain.hpp"
#include "io/pipeline.hpp"
#include "play/counter.hpp"
#include "play/play.hpp"

namespace CLI {
class App;
}

namespace quasar::cli {

struct OutputArgs {
  std::vector<std::string> strategy_out;
  std::size_t dot_max_states = 400;
};

/// --strategy-out (repeatable) and --dot-max-states.
void add_output_options(CLI::App* app, OutputArgs& args);

/// Before the run: at most one file per format (JSON, DOT), every path absent or a regular
/// file. Throws Error(usage / io).
void check_outputs(const OutputArgs& args);

/// The lost game explained: the human's counter-strategy, its plain play (the "counter_play"
/// key) and the explanation (io/explain.hpp).
struct LostGame {
  play::CounterStrategy strategy;
  play::CounterPlay play;
  io::Explanation explanation;
};
/// Builds the explicit game if the run has none (symbolic engine). `conjuncts`: re-solve
/// the task without each top-level conjunct (--explain).
LostGame explain_lost(io::RunResult& r, const Deadline& deadline, bool conjuncts);
nlohmann::json counter_play_json(const io::RunResult& r, const play::CounterPlay& play);

/// Writes every --strategy-out file: the robot's strategy, or with `lost` the human's
/// counter-strategy. A file that cannot be produced (DOT over --dot-max-states) does not
/// stop the others: its message is returned in `failed`.
struct WrittenOutputs {
  std::vector<std::string> written, failed;
};
WrittenOutputs write_strategies(const OutputArgs& args, const io::RunResult& r,
                                const LostGame* lost, const Deadline& deadline);

/// The plays `solve` prints: one rollout (--rollout) and N rollouts per human type
/// (--simulate N), of whatever strategy the run has (the strategy contract).
struct PlayRequest {
  std::optional<play::HumanPolicy> rollout;
  std::uint64_t seed = 0;
  std::uint32_t max_steps = 1000;
  double epsilon = 0.1;
  std::uint64_t simulate = 0;  ///< plays per human type; 0 = none
};
struct PlayResults {
  std::optional<play::Play> rollout;
  std::vector<play::SimulationStats> simulation;  ///< adversarial, cooperative, random, ε-greedy
};
/// Nothing when the run has no strategy to play (RunResult::playable).
PlayResults run_plays(const PlayRequest& request, const io::RunResult& r);
/// Adds "rollout" and "simulation" to a --json report.
void put_plays(nlohmann::json& j, const PlayResults& plays, const PlayRequest& request,
               const io::RunResult& r);
/// The text of the rollout ("\nrollout (P human):\n...") and of the simulation table.
std::string plays_text(const PlayResults& plays, const PlayRequest& request,
                       const io::RunResult& r);
/// True when the rollout did not complete the task (exit 3); says why on stderr.
bool report_unfinished(const PlayResults& plays, const PlayRequest& request,
                       synth::Objective objective);

/// The text reports' shared lines: "time:" (every phase and the total) and, when the run
/// was checked, "verified:".
std::string time_line(const io::RunResult& r);
std::string verified_line(bool ok, const std::string& message);

}  // namespace quasar::cli
