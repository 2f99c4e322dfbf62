// quasar::io strategy writers: JSON (every state of the deterministic strategy's outcome,
// as variable assignments with names, its action with PDDL name and arguments, its value)
// and DOT (for small strategies).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "common/files.hpp"
#include "game/arena.hpp"
#include "play/counter.hpp"
#include "play/rollout.hpp"

namespace quasar::io {

/// Every position of the strategy's outcome (one path for every objective, written from
/// the strategy contract): {"format", "objective", "tie_break", "states": [{"id", "atoms":
/// [true atoms], "vars": {name: value}, "k"?, "dfa", the strategy's memory words by name
/// (regret: "u", "b"; admissible: "cost", "promise", "lock"), "accepting", "value" (regret:
/// "regret"), "action": {"name", "args", "op", "cost"}|null, the action's note (regret:
/// "best_alternative"), "optimal": [names of the allowed actions], "successors": [{"human":
/// name|"pass", "to": id}]}], "truncated"}, plus "initial_value" (regret: "regret" and a
/// "memory" description), "budget" when the strategy has one, "permissive": true and
/// "memory" for admissible strategies. Format "quasar-strategy/1" (regret:
/// "quasar-regret-strategy/1").
nlohmann::json strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                             const play::Outcome& outcome, const synth::Strategy& strategy);

/// Graphviz digraph of the outcome; throws Error(usage) above max_nodes nodes.
std::string strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                         const play::Outcome& outcome, const synth::Strategy& strategy,
                         std::size_t max_nodes = 400);

/// Writes text to path atomically (common/files.hpp: a fresh O_EXCL temporary file, fsync,
/// rename; cleaned up on a fatal signal). Throws Error(io).
using ::quasar::write_file_atomic;

/// The human's counter-strategy of a lost game (play::counter_strategy) as JSON / DOT.
nlohmann::json counter_strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                                     const play::CounterStrategy& strategy);
std::string counter_strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                                 const play::CounterStrategy& strategy,
                                 std::size_t max_nodes = 400);

}  // namespace quasar::io
