// quasar::play — playing a solved game step by step: a person (or a script, or a human
// policy) answers for the human, the robot follows its strategy.
//
// Three layers, none of which prints:
//  - StrategyModel: what a play needs of a strategy (positions, every enabled robot action
//    with its value, the human's responses). SolutionModel adapts any engine's
//    synth::Solution (min-max, cooperative, qualitative); a regret model adds u, b and the
//    regret value to positions.
//  - Play / Step: the record of a play (what `--record` writes and `quasar view` shows).
//  - play_interactive(): the loop, driven by a PlayIo (the CLI renders and reads lines;
//    tests script it); autoplay(): the same steps with a HumanPolicy instead of a person.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "game/explicit_game.hpp"
#include "play/rollout.hpp"
#include "synth/regret.hpp"
#include "synth/solution.hpp"

namespace quasar::play {

/// Where a play stands: a product state, plus the regret game's utility u (cost so far)
/// and best alternative b (kInf until one is seen). Non-regret models carry u and b along
/// but their values do not depend on them.
struct Position {
  std::uint32_t game_state = 0;
  std::uint32_t dfa_state = 0;
  std::int64_t u = 0;
  dd::Value b = dd::kInf;
  bool operator==(const Position&) const = default;
};

/// A robot action enabled at a position, with the strategy's value of playing it there
/// (σ(x, a): for min-max cost + worst successor value, cooperative cost + best, regret the
/// worst regret).
struct RobotOption {
  std::uint32_t op = 0;  ///< index into task.operators
  std::int64_t cost = 0;
  dd::Value value = dd::kInf;
  bool optimal = false;  ///< among the strategy's optimal actions
};

/// A human response to a robot action: pass (op = game::kNoMove) or a human operator.
struct HumanOption {
  std::uint32_t op = game::kNoMove;
  Position to;
  dd::Value value = dd::kInf;  ///< value of the position it leads to
};

class StrategyModel {
 public:
  virtual ~StrategyModel() = default;
  virtual const game::ExplicitGame& game() const = 0;
  virtual synth::Objective objective() const = 0;
  /// True when positions carry regret data (u, b, regret values).
  virtual bool regret() const { return false; }
  virtual Position initial() const = 0;
  virtual bool accepting(const Position& p) const = 0;
  /// The strategy's value at p (kInf: losing).
  virtual dd::Value value(const Position& p) const = 0;
  /// Every enabled robot action at p, in the game graph's order (empty when accepting).
  virtual std::vector<RobotOption> robot_options(const Position& p) const = 0;
  /// The human's responses to robot operator `op` at p, pass first (empty: op not enabled).
  virtual std::vector<HumanOption> responses(const Position& p, std::uint32_t op) const = 0;
};

/// Model of a min-max / cooperative / qualitative Solution on the explicit game graph.
/// Keeps references: game, dfa and solution must outlive it.
std::unique_ptr<StrategyModel> solution_model(const game::ExplicitGame& game,
                                              const game::DfaView& dfa,
                                              const synth::Solution& solution);

/// Model of a regret strategy (finite memory: positions carry u and b): robot options are
/// valued by the worst regret value of their successors (kInf beyond the budget), the
/// successor's b is min(b, ba(action)). Keeps references like solution_model.
std::unique_ptr<StrategyModel> regret_model(const game::ExplicitGame& game,
                                            const game::DfaView& dfa,
                                            const synth::RegretSolution& solution);

struct Step {
  Position before;
  dd::Value value_before = dd::kInf;
  std::vector<std::uint32_t> optimal;  ///< the strategy's optimal robot operators at `before`
  std::uint32_t robot_op = 0;
  dd::Value robot_value = dd::kInf;  ///< σ(before, robot_op)
  std::int64_t cost = 0;
  std::uint32_t human_op = game::kNoMove;
  Position after;
  dd::Value value_after = dd::kInf;
  std::int64_t cost_so_far = 0;
};

struct Play {
  synth::Objective objective = synth::Objective::minmax;
  bool regret = false;
  Position initial;
  dd::Value initial_value = dd::kInf;
  std::vector<Step> steps;
  bool finished = false;  ///< the task was completed (accepting DFA state)
  std::string end;        ///< why the play stopped
  std::int64_t total_cost() const { return steps.empty() ? 0 : steps.back().cost_so_far; }
  const Position& current() const { return steps.empty() ? initial : steps.back().after; }
  /// Regret of the play (regret models only, once finished): u − min(u, b) at the end.
  std::optional<dd::Value> play_regret() const;
};

/// What the loop asks the person to do; the CLI renders each event.
class PlayIo {
 public:
  virtual ~PlayIo() = default;
  /// The robot's turn at the play's current position: every enabled action with its value
  /// (the optimal ones marked); options[chosen] is the robot's choice (the deterministic
  /// tie-break), played at once unless `choosing` (the person picks, list numbered from 1).
  /// `all`: the person asked to see every action (else showing the optimal ones suffices).
  virtual void robot_turn(const Play& play, std::span<const RobotOption> options, bool choosing,
                          std::size_t chosen, bool all) = 0;
  /// The human's turn after robot operator robot_op: responses numbered from 1, pass first.
  virtual void human_turn(const Play& play, std::uint32_t robot_op,
                          std::span<const HumanOption> responses) = 0;
  enum class Notice {
    bad_input,  ///< detail: what was typed; then the same question is asked again
    help,       ///< the commands
    undone,     ///< detail: how many steps remain
    nothing_to_undo,
  };
  virtual void notice(Notice kind, std::string_view detail) = 0;
  /// One line of input without its newline; nullopt at end of input (treated as quit).
  virtual std::optional<std::string> read_line() = 0;
};

struct PlayOptions {
  bool choose_robot = false;  ///< the person picks the robot's actions too
  std::uint32_t max_steps = 1000;
};

/// A command typed at a prompt. Numbers are 1-based positions in the list shown.
struct PlayCommand {
  enum Kind { pick, undo, quit, help, show_all, invalid } kind = invalid;
  std::size_t index = 0;  ///< for pick: 0-based
};
/// Parses one line against a list of n entries: "3" (1 ≤ 3 ≤ n), "u", "q", "?"/"h", "a",
/// "p" (the first entry: pass at a human turn). Anything else, and numbers outside [1, n],
/// are invalid. An empty line picks `default_index` when given.
PlayCommand parse_command(std::string_view line, std::size_t n,
                          std::optional<std::size_t> default_index = std::nullopt);

/// Plays from the model's initial position until the task is completed, the person
/// quits (q or end of input), no winning action is left, or max_steps.
Play play_interactive(const StrategyModel& model, PlayIo& io, const PlayOptions& options = {});

/// The same play with a HumanPolicy answering (adversarial: the response of highest value,
/// cooperative: lowest, pass, random from `seed`); the robot plays its deterministic choice.
Play autoplay(const StrategyModel& model, HumanPolicy policy, std::uint64_t seed = 0,
              std::uint32_t max_steps = 1000);

/// Whether a human response matters: it raises the strategy's value above what passing
/// leads to (min-max: the robot's worst case), and by how much (kInf: the robot then
/// loses). Without a pass among the responses, against the lowest response.
struct ResponseEffect {
  bool matters = false;
  dd::Value by = 0;
};
std::vector<ResponseEffect> response_effects(std::span<const HumanOption> responses);

/// Text of a value: "inf" for kInf.
std::string value_text(dd::Value v);

}  // namespace quasar::play
