// quasar::play counter-strategies — why a game is lost (exit 2): the human's winning
// strategy against every robot strategy, and a short witness play.
//
// Works from any engine's Solution (explicit or symbolic): the robot loses from a product
// state iff its value is infinite. At a losing state every robot choice has a response
// (a "counter") whose successor is losing too; the human plays it — the pass when the pass
// already keeps the robot losing, else the first such move in the arena's order. Following
// the counters never reaches an accepting state, so the play cycles or the robot gets stuck.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/explicit_game.hpp"
#include "play/play.hpp"
#include "play/rollout.hpp"
#include "synth/solution.hpp"

namespace quasar::play {

/// The human's counter-strategy on the losing product states reachable from the initial
/// state when the robot may play anything and the human answers with its counters.
struct CounterStrategy {
  struct Counter {
    std::uint32_t robot_op = 0;
    std::uint32_t human_op = game::kNoMove;  ///< kNoMove = passing suffices
    std::uint32_t to = 0;                    ///< node index of the successor
  };
  struct Node {
    PlayState state;
    std::vector<Counter> counters;  ///< one per robot choice (empty: the robot is stuck)
  };
  std::vector<Node> nodes;  ///< BFS order; node 0 is the initial state
  bool truncated = false;   ///< max_nodes reached
};

/// Throws Error(usage) if the initial state is winning for the robot, Error(internal) if
/// the solution's values leave a robot choice at a losing state without a counter.
CounterStrategy counter_strategy(const game::ExplicitGame& game, const game::DfaView& dfa,
                                 const synth::Solution& solution, std::uint64_t max_nodes = 0,
                                 const Deadline& deadline = {});

/// One play against the counter-strategy: at each step the robot tries the choice that
/// leads to a state not seen yet (else the first), the human counters it. Ends on a cycle,
/// when the robot is stuck, or after max_steps.
struct CounterStep {
  PlayState before;
  std::uint32_t robot_op = 0;
  std::uint32_t human_op = game::kNoMove;
  PlayState after;
  std::uint32_t robot_choices = 0;  ///< robot actions available here, all countered
};
struct CounterPlay {
  PlayState initial;
  std::vector<CounterStep> steps;
  std::string end;             ///< "cycle", "stuck" or "max_steps"
  std::uint32_t cycle_to = 0;  ///< end == "cycle": the step whose state the play returns to
};

CounterPlay counter_play(const CounterStrategy& strategy, std::uint32_t max_steps = 30);

/// One line per step, and a last line saying how the play ends.
std::string format_counter_play(const game::Arena& arena, const game::ExplicitGame& game,
                                const CounterPlay& play);

}  // namespace quasar::play

namespace quasar::play {

/// The worst-case play of a min-max strategy and where the human's moves raise its cost:
/// for each step in which the human intervenes, the value of the state it leads to and the
/// value the pass would have led to (kInf when passing is not possible).
struct Intervention {
  std::uint32_t step = 0;  ///< index into the rollout's steps
  std::uint32_t human_op = 0;
  dd::Value value_after = dd::kInf;    ///< remaining cost after the human's move
  dd::Value value_if_pass = dd::kInf;  ///< remaining cost had the human passed
};
struct WorstCase {
  Play play;                                ///< the adversarial rollout
  std::vector<Intervention> interventions;  ///< the moves that raise the remaining cost
};
WorstCase explain_worst_case(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::Solution& solution, std::uint32_t max_steps = 1000);

/// "step 2: the human moves human-move(b1,l6,l7): remaining cost 5 instead of 3 (+2)".
std::string format_interventions(const game::Arena& arena, const WorstCase& w);

}  // namespace quasar::play
