// quasar::io reports — the JSON objects `quasar solve --json` prints (one shared builder for
// the CLI, the C++ façade and the Python module; keys documented in docs/formats.md).
#pragma once

#include <nlohmann/json.hpp>

#include "io/pipeline.hpp"
#include "play/play.hpp"
#include "play/rollout.hpp"

namespace quasar::io {

/// Version tags of the JSON formats (docs/formats.md); bumped when a key changes meaning.
inline constexpr const char* kResultFormat = "quasar-result/1";
inline constexpr const char* kStrategyFormat = "quasar-strategy/1";
inline constexpr const char* kRolloutFormat = "quasar-rollout/1";
inline constexpr const char* kRegretResultFormat = "quasar-regret-result/1";
inline constexpr const char* kRegretStrategyFormat = "quasar-regret-strategy/1";
inline constexpr const char* kRegretRolloutFormat = "quasar-regret-rollout/1";
inline constexpr const char* kSimulationFormat = "quasar-simulation/1";

/// Sizes of a run's game and product (edges as the reference counts them; nullopt when the
/// graph was not built explicitly, states then come from the engine's statistics or are 0).
struct RunSizes {
  std::uint64_t game_states = 0;
  std::optional<std::uint64_t> game_edges;
  std::uint64_t product_states = 0;
  std::optional<std::uint64_t> product_edges;
};
RunSizes run_sizes(const RunResult& run);

/// The `solve --json` object of a run (without "rollout"): format, scenario, objective,
/// engine, tr, algorithm, value, winning, iterations, bool_vars, dfa_states, game, product,
/// time_s, verified, verify_message?, stats. A regret run ("quasar-regret-result/1") has
/// instead of product: min_budget, budget, coop_value, graph_of_utility,
/// graph_of_best_response, best_alternatives, iterations {minmax, coop, regret},
/// optimality_certified? (docs/formats.md).
nlohmann::json result_json(const RunResult& run);

/// "engine_choice" of a result: what `--engine auto` picked (solver, engine, algorithm,
/// store), why, and the estimates it read; null when the engine was named.
nlohmann::json engine_choice_json(const RunResult& run);

/// The `solve --json` object of a stochastic run (--objective expected / probability;
/// "quasar-stochastic-result/1", docs/formats.md); result_json returns it for such runs.
nlohmann::json stochastic_result_json(const RunResult& run);
inline constexpr const char* kStochasticResultFormat = "quasar-stochastic-result/1";

/// The true atoms of a game state, as a list of spellings ("on(b0,l1)").
nlohmann::json atoms_json(const game::Arena& arena, const game::ExplicitGame& game,
                          std::uint32_t game_state);

/// A rollout of any strategy (play::autoplay): {"format", "policy", "seed", "initial":
/// {atoms, k?, dfa, memory?, value}, "steps": [{"state", "atoms", "k"?, "dfa", memory?,
/// "robot", "human", "cost", "cost_so_far", "value"}], "final": {atoms, k?, dfa, memory?},
/// "reached", "end", "total_cost", "cut_off"? (true when stopped at max_steps or by a
/// cycle)}; memory = "memory": {the strategy's memory words by name}. A regret rollout
/// ("quasar-regret-rollout/1") names its memory "utility" and "best_alternative", its values
/// "regret_value", adds per step "robot_best_alternative" and ends with "regret" (the
/// play's final regret) instead of "total_cost".
nlohmann::json rollout_json(const game::Arena& arena, const game::ExplicitGame& game,
                            const play::Play& rollout, play::HumanPolicy policy,
                            std::uint64_t seed);

/// `solve --simulate N` ("quasar-simulation/1"): {"format", "seed", "humans": [{"human",
/// "runs", "successes", "success_rate", "success_rate_ci95", "cut_off", "mean_cost",
/// "mean_cost_ci95", "epsilon"?}]}.
nlohmann::json simulation_json(std::span<const play::SimulationStats> stats, std::uint64_t seed,
                               double epsilon);

}  // namespace quasar::io
