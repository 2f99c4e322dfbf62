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

/// {"format", "objective", "initial_value", "tie_break", "states": [{"id", "atoms": [true
/// atoms], "vars": {name: value}, "k"?, "dfa",
/// "accepting", "value", "action": {"name", "args", "op", "cost"}|null, "optimal": [names],
/// "successors": [{"human": name|"pass", "to": id}]}], "truncated"}.
nlohmann::json strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                             const play::Outcome& outcome, synth::Objective objective);

/// Graphviz digraph of the outcome; throws Error(usage) above max_nodes nodes.
std::string strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                         const play::Outcome& outcome, std::size_t max_nodes = 400);

/// The regret strategy with its memory: {"objective": "regret", "budget", "regret",
/// "memory": "u = utility so far, b = best alternative so far (null = none)", "states": [{"id",
/// "vars", "dfa", "u", "b", "accepting", "regret" (the state's regret value), "action"
/// (as above, or null), "best_alternative" (ba of the action), "optimal": [names],
/// "successors": [{"human", "to"}]}], "truncated"} — one entry per G^br state the strategy
/// reaches.
nlohmann::json regret_strategy_json(const game::Arena& arena, const game::ExplicitGame& game,
                                    const play::RegretOutcome& outcome, dd::Value budget);

/// Graphviz digraph of the regret strategy's outcome; Error(usage) above max_nodes nodes.
std::string regret_strategy_dot(const game::Arena& arena, const game::ExplicitGame& game,
                                const play::RegretOutcome& outcome, std::size_t max_nodes = 400);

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
