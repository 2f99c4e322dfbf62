// quasar::play — plays of a solved game: the strategy's outcome graph (every human
// response, from the initial state) and rollouts against a human policy.
//
// Both work from any engine's Solution (its optimal_ops / value per product state) on the
// reachable game graph and the task's DFA, stepping the product themselves.
// The robot always plays the deterministic choice (the first optimal operator = lowest
// operator index).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/explicit_game.hpp"
#include "synth/regret.hpp"
#include "synth/solution.hpp"

namespace quasar::play {

/// A product state of a play.
struct PlayState {
  std::uint32_t game_state = 0;
  std::uint32_t dfa_state = 0;
};

/// Outcome graph of the deterministic strategy: nodes in BFS order from the initial state.
struct Outcome {
  struct Node {
    PlayState state;
    dd::Value value = dd::kInf;  ///< the solution's value
    bool accepting = false;
    std::int64_t choice = -1;  ///< game-graph choice played (-1: accepting or no move)
    std::vector<std::uint32_t> optimal_ops;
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
/// max_nodes (0 = no limit). Throws Error(time_limit) on the deadline.
Outcome strategy_outcome(const game::ExplicitGame& game, const game::DfaView& dfa,
                         const synth::Solution& solution, std::uint64_t max_nodes = 0,
                         const Deadline& deadline = {});

enum class HumanPolicy {
  adversarial,  ///< the response whose successor has the highest value (first on ties)
  cooperative,  ///< the lowest value (first on ties)
  pass,         ///< always pass (the no-move response; the first one if there is none)
  random,       ///< uniform, from a seeded generator
};
/// "adversarial" | "cooperative" | "pass" | "random"; throws Error(usage) otherwise.
HumanPolicy parse_policy(const std::string& s);
const char* to_string(HumanPolicy p);

struct RolloutStep {
  PlayState before;
  std::uint32_t robot_op = 0;
  std::uint32_t human_op = game::kNoMove;  ///< kNoMove = the human passed
  PlayState after;
  std::int64_t cost = 0;  ///< of this step
  std::int64_t cost_so_far = 0;
  dd::Value value_before = dd::kInf;
};

struct Rollout {
  PlayState initial;
  dd::Value initial_value = dd::kInf;
  std::vector<RolloutStep> steps;
  bool reached = false;  ///< the task was completed (accepting DFA state)
  std::string end;       ///< why the play stopped
  /// A deterministic play came back to a position (it would repeat forever): stopped there.
  bool cycled = false;
};

Rollout rollout(const game::ExplicitGame& game, const game::DfaView& dfa,
                const synth::Solution& solution, HumanPolicy policy, std::uint64_t seed = 0,
                std::uint32_t max_steps = 1000);

/// "[ready(l0) on(b0,else) on(b1,l7)]" (+ " k=2" with a human bound): the state's true atoms.
std::string format_state(const game::Arena& arena, const game::ExplicitGame& game,
                         std::uint32_t game_state);
/// "transit(b0,l0,l1)", or "pass" for kNoMove.
std::string format_op(const game::Arena& arena, std::uint32_t op);
/// One line per step: state, robot action, human response, cost so far.
std::string format_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                           const Rollout& r);

// --- regret strategies (finite memory: the utility u and the best alternative b) --------

/// A G^br state of a play: product state plus u (cost so far) and b (kInf = none yet).
struct RegretPlayState {
  std::uint32_t game_state = 0;
  std::uint32_t dfa_state = 0;
  dd::Value u = 0;
  dd::Value b = dd::kInf;
};

/// Outcome of the regret strategy's deterministic choice, every human response, from
/// (s0, z0, 0, ∞), nodes in BFS order.
struct RegretOutcome {
  struct Node {
    RegretPlayState state;
    dd::Value value = dd::kInf;  ///< regret value of the state (leaf: its regret)
    bool accepting = false;
    std::int64_t choice = -1;               ///< game-graph choice played (-1: leaf or no move)
    dd::Value best_alternative = dd::kInf;  ///< ba of the played action
    std::vector<std::uint32_t> optimal_ops;
  };
  std::vector<Node> nodes;
  std::vector<Outcome::Edge> edges;
  bool truncated = false;
};

RegretOutcome regret_outcome(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::RegretSolution& solution, std::uint64_t max_nodes = 0,
                             const Deadline& deadline = {});

struct RegretStep {
  RegretPlayState before;
  dd::Value value_before = dd::kInf;  ///< regret value of `before`
  std::uint32_t robot_op = 0;
  dd::Value best_alternative = dd::kInf;  ///< ba of robot_op at `before`
  std::uint32_t human_op = game::kNoMove;
  RegretPlayState after;
};

struct RegretRollout {
  RegretPlayState initial;
  dd::Value initial_value = dd::kInf;
  std::vector<RegretStep> steps;
  bool reached = false;
  dd::Value final_regret = dd::kInf;  ///< u − min(u, b) at the end, if reached
  std::string end;
};

/// A play of the regret strategy against a human policy (adversarial / cooperative: the
/// response with the highest / lowest regret value of its successor).
RegretRollout regret_rollout(const game::ExplicitGame& game, const game::DfaView& dfa,
                             const synth::RegretSolution& solution, HumanPolicy policy,
                             std::uint64_t seed = 0, std::uint32_t max_steps = 1000);

/// One line per step: state, utility so far, best alternative so far, regret value, robot
/// action and its best alternative, human response.
std::string format_regret_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                                  const RegretRollout& r);

}  // namespace quasar::play
