// quasar::play explanations of a lost game — where the task dies, which human moves
// matter, a short witness play, and the largest human bound K that the robot still wins.
//
// Everything is computed on the reachable product of an explicit game with the task's DFA
// (game::build_product), from scratch, so it works after either engine. Definitions
// (docs/semantics.md, "Explaining a lost game"):
//  - winning: the robot can force the task (min-max value finite);
//  - alive: the robot could finish if the human passed from now on (a one-player
//    reachability on the pass responses); dead = not alive;
//  - a human move matters when the pass, at that step, would have led to a winning state;
//  - the witness: the human plays a counter-strategy that passes unless the pass would let
//    the robot win, and then picks the move that kills the task soonest (the human's
//    attractor to the dead states, in layers); the robot follows its plan for a passing
//    human (the cheapest finish if the human passed from then on; among equal ones, a
//    choice the human cannot kill at once). It stops at the first dead state or repeated
//    position.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/explicit_game.hpp"
#include "play/rollout.hpp"

namespace quasar::play {

struct WitnessStep {
  PlayState before;
  std::uint32_t robot_op = 0;
  std::int64_t cost = 0;
  std::uint32_t human_op = game::kNoMove;  ///< kNoMove = the human passes
  PlayState after;
  bool matters = false;     ///< a human move whose pass would have let the robot win
  bool dead_after = false;  ///< `after` is dead
};

struct Witness {
  PlayState initial;
  bool initial_dead = false;
  std::vector<WitnessStep> steps;
  std::string end;            ///< "dead", "loop" or "max_steps"
  std::uint32_t loop_to = 0;  ///< end == "loop": the position (0 = initial) it returns to
  std::optional<std::uint32_t> dead_step;        ///< position of the first dead state (0 = initial)
  std::vector<std::uint32_t> moves_that_matter;  ///< step numbers (1-based)
};

/// The witness of a lost game. Throws Error(usage) when the robot wins from the initial
/// state.
Witness explain_witness(const game::ExplicitGame& game, const game::DfaView& dfa,
                        std::uint32_t max_steps = 1000, const Deadline& deadline = {});

/// The largest K for which the robot wins against a human limited to K interventions.
struct BoundAnswer {
  enum class Kind { none, finite, every } kind = Kind::none;
  std::uint32_t k = 0;  ///< kind == finite
  /// Layers computed (W_0 … W_{layers-1}); "every" is proved by W_{n+1} = W_n.
  std::uint32_t layers = 0;
};

/// `unbounded` is the game without an intervention counter (explore of the arena with no
/// human bound). W_0 = states the robot wins against a passing human; W_{k+1} = those it
/// wins when the pass keeps the bound and every human move leads into W_k. The sequence
/// decreases, so once W_{n+1} = W_n every larger bound gives the same set ("every" when
/// the initial state is in it). `below`: only bounds < below are asked about (the
/// scenario's own bound, which is lost); nullopt = every bound.
BoundAnswer largest_realizable_bound(const game::ExplicitGame& unbounded, const game::DfaView& dfa,
                                     std::optional<std::uint32_t> below,
                                     const Deadline& deadline = {});

/// One line per step with the state in words, the DFA state, both moves, and marks for
/// the moves that matter and the step where the task dies; then how the witness ends.
std::string format_witness(const game::Arena& arena, const game::ExplicitGame& game,
                           const Witness& w);

}  // namespace quasar::play
