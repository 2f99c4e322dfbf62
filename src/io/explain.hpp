// quasar::io explanations of a lost game: play::explain_witness and
// play::largest_realizable_bound on the run's game, plus the top-level conjuncts of the task
// that the human can block (each dropped in turn and the rest re-solved through
// run_pipeline). Shared by `quasar solve`, the façade and Python; keys in docs/formats.md.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "io/pipeline.hpp"
#include "play/counter.hpp"
#include "play/explain.hpp"

namespace quasar::io {

/// The counter-strategy file of a lost game (`solve --strategy-out` in a lost game).
inline constexpr const char* kCounterStrategyFormat = "quasar-counter-strategy/1";

struct ExplainOptions {
  /// Re-solve the task without each top-level conjunct (one pipeline run per conjunct).
  bool conjuncts = true;
  std::uint32_t max_steps = 1000;  ///< witness length limit
  Deadline deadline;
};

struct Explanation {
  play::Witness witness;
  play::BoundAnswer bound;
  /// The conjuncts whose removal makes the task winnable (min-max); nullopt: not computed.
  std::optional<std::vector<std::string>> blockable;
};

/// The top-level conjuncts of an LTLf formula as text (the formula itself when it is not a
/// conjunction). Error(input) on a syntax error.
std::vector<std::string> top_level_conjuncts(const std::string& formula);

/// Explains a lost run (builds its explicit game when it has none). Error(usage) when the
/// robot wins.
Explanation explain_lost_game(RunResult& run, const ExplainOptions& options = {});

/// {"dead_step", "moves_that_matter", "largest_realizable_bound", "blockable_conjuncts",
///  "witness": {"initial": POS, "steps": [{"step", "robot", "cost", "human", "matters",
///  "after": POS}], "end", "loop_to"?}}, POS = {"state", "atoms", "k"?, "dfa", "dead"}.
nlohmann::json explanation_json(const RunResult& run, const Explanation& e);

/// The witness as a play record ("quasar-play", what `quasar view` shows) with the
/// explanation: top-level "explanation", per step "matters", per state "dead".
nlohmann::json witness_play_json(const RunResult& run, const Explanation& e);

/// The counter-strategy file: "format" (kCounterStrategyFormat), the human's counters per
/// state (strategy_writer's counter_strategy_json), "explanation" and "witness_play" (the
/// witness as a play record, which `quasar view` draws).
nlohmann::json counter_strategy_file_json(const RunResult& run,
                                          const play::CounterStrategy& strategy,
                                          const Explanation& e);
/// Whether a JSON document is such a file.
bool is_counter_strategy_json(const nlohmann::json& j);

/// The explanation for a terminal: the witness, the dead step, the moves that matter, the
/// largest realizable bound and the blockable conjuncts.
std::string format_explanation(const RunResult& run, const Explanation& e);

}  // namespace quasar::io
