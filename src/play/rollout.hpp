// quasar::play — plays of a solved game: the strategy's outcome graph (every human
// response, from the initial position) and the humans that answer in a rollout.
//
// Both work from any strategy of the contract (synth/strategy.hpp): positions carry the
// strategy's memory, so min-max, regret and admissible strategies share one outcome graph
// and one rollout (play.hpp: autoplay). The robot plays the strategy's deterministic
// choice (the first allowed action, Strategy::tie_break).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/explicit_game.hpp"
#include "synth/strategy.hpp"

namespace quasar::play {

/// A product state without memory (the human's counter-strategy of a lost game).
struct PlayState {
  std::uint32_t game_state = 0;
  std::uint32_t dfa_state = 0;
};

/// Where a play stands: a product state and the strategy's memory.
using Position = synth::Position;
/// A human response to a robot action: pass (human_op = game::kNoMove) or a human
/// operator, the position it leads to and its value.
using HumanOption = synth::Successor;

/// Outcome graph of the deterministic strategy: positions in BFS order from the initial one.
struct Outcome {
  struct Node {
    Position position;
    dd::Value value = dd::kInf;  ///< the strategy's value
    bool accepting = false;
    std::int64_t choice = -1;            ///< game-graph choice played (-1: accepting or no move)
    std::vector<std::uint32_t> allowed;  ///< the strategy's allowed operators, ascending
    std::optional<dd::Value> note;       ///< Strategy::action_note of the action played
  };
  struct Edge {
    std::uint32_t from = 0, to = 0;
    std::uint32_t human_op = game::kNoMove;
  };
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  bool truncated = false;  ///< max_nodes reached
};

/// Explores the strategy's outcome (every human response); stops adding nodes beyond
/// max_nodes (0 = no limit). Throws Error(time_limit) on the deadline. A strategy that
/// allows nothing at its initial position has that one node.
Outcome strategy_outcome(const synth::Strategy& strategy, std::uint64_t max_nodes = 0,
                         const Deadline& deadline = {});

enum class HumanPolicy {
  adversarial,     ///< the response whose successor has the highest value (first on ties)
  cooperative,     ///< the lowest value (first on ties)
  pass,            ///< always pass (the no-move response; the first one if there is none)
  random,          ///< uniform, from a seeded generator
  epsilon_greedy,  ///< cooperative, but with probability ε a uniform random response
};
/// "adversarial" | "cooperative" | "pass" | "random" | "epsilon-greedy"; throws
/// Error(usage) otherwise.
HumanPolicy parse_policy(const std::string& s);
const char* to_string(HumanPolicy p);

/// Who answers for the human in a rollout. An implementation sees the responses with the
/// values of the positions they lead to and picks one (an index into `responses`).
/// The stochastic human of issue 23 implements this interface.
class Human {
 public:
  virtual ~Human() = default;
  virtual std::size_t respond(const Position& at, std::uint32_t robot_op,
                              std::span<const HumanOption> responses) = 0;
  /// A deterministic human picks by the position alone: a play against it that comes
  /// back to a position repeats forever (autoplay stops there).
  virtual bool deterministic() const = 0;
};

/// The human of a policy; `seed` drives random and ε-greedy, `epsilon` in [0, 1] (ε-greedy
/// only). Error(usage) for an ε outside [0, 1].
std::unique_ptr<Human> make_human(HumanPolicy policy, std::uint64_t seed = 0, double epsilon = 0.1);

/// "[ready(l0) on(b0,else) on(b1,l7)]" (+ " k=2" with a human bound): the state's true atoms.
std::string format_state(const game::Arena& arena, const game::ExplicitGame& game,
                         std::uint32_t game_state);
/// "transit(b0,l0,l1)", or "pass" for kNoMove.
std::string format_op(const game::Arena& arena, std::uint32_t op);

}  // namespace quasar::play
