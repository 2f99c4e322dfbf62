// quasar::play — playing a solved game step by step: a person (or a script, or a human
// policy) answers for the human, the robot follows its strategy.
//
// Everything here is written once against the strategy contract (synth/strategy.hpp):
// min-max, cooperative, qualitative, regret and admissible strategies play the same way;
// a position carries whatever memory the strategy needs. None of it prints:
//  - robot_options / responses: what a turn offers (every enabled robot action with its
//    value, the human's responses with the positions they lead to);
//  - Play / Step: the record of a play (what `--record` writes and `quasar view` shows);
//  - play_interactive(): the loop, driven by a PlayIo (the CLI renders and reads lines;
//    tests script it); autoplay(): the same steps with a Human answering instead of a person.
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
#include "synth/strategy.hpp"

namespace quasar::play {

/// A robot action enabled at a position, with the strategy's value of playing it there
/// (σ(x, a): for min-max cost + worst successor value, cooperative cost + best, regret the
/// worst regret).
struct RobotOption {
  std::uint32_t op = 0;  ///< index into task.operators
  std::int64_t cost = 0;
  dd::Value value = dd::kInf;
  bool optimal = false;  ///< among the actions the strategy allows
};

/// Every enabled robot action at p, in the game graph's order (empty when accepting).
std::vector<RobotOption> robot_options(const synth::Strategy& strategy, const Position& p);
/// The human's responses to robot operator `op` at p, pass first (empty: op not enabled).
std::vector<HumanOption> responses(const synth::Strategy& strategy, const Position& p,
                                   std::uint32_t op);

struct Step {
  Position before;
  dd::Value value_before = dd::kInf;
  std::vector<std::uint32_t> optimal;  ///< the strategy's allowed robot operators at `before`
  std::uint32_t robot_op = 0;
  dd::Value robot_value = dd::kInf;  ///< σ(before, robot_op)
  /// Strategy::action_note of robot_op at `before` (regret: its best alternative).
  std::optional<dd::Value> note;
  std::int64_t cost = 0;
  std::uint32_t human_op = game::kNoMove;
  Position after;
  dd::Value value_after = dd::kInf;
  std::int64_t cost_so_far = 0;
};

struct Play {
  synth::Objective objective = synth::Objective::minmax;
  bool regret = false;  ///< positions carry the regret memory (u, b)
  /// Names of the memory words positions show (Strategy::memory_names).
  std::vector<std::string> memory;
  Position initial;
  dd::Value initial_value = dd::kInf;
  std::vector<Step> steps;
  bool finished = false;  ///< the task was completed (accepting DFA state)
  std::string end;        ///< why the play stopped
  bool cut_off = false;   ///< stopped at max_steps before the task was completed
  /// Finished, but costing more than the strategy's budget: a loss (admissible objectives).
  bool over_budget = false;
  /// A deterministic play came back to a position (it would repeat forever): stopped there.
  bool cycled = false;
  std::int64_t total_cost() const { return steps.empty() ? 0 : steps.back().cost_so_far; }
  const Position& current() const { return steps.empty() ? initial : steps.back().after; }
  /// Regret of the play (regret strategies only, once finished): u − min(u, b) at the end.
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

/// Plays from the strategy's initial position until the task is completed, the person
/// quits (q or end of input), the strategy allows nothing, or max_steps.
Play play_interactive(const synth::Strategy& strategy, PlayIo& io, const PlayOptions& options = {});

/// The same play with a Human answering; the robot plays its deterministic choice. A play
/// against a deterministic human stops at its first repeated position (Play::cycled).
/// This is the rollout of every objective (`solve --rollout`, `--html`, the façade).
Play autoplay(const synth::Strategy& strategy, Human& human, std::uint32_t max_steps = 1000);
/// autoplay against make_human(policy, seed, epsilon).
Play autoplay(const synth::Strategy& strategy, HumanPolicy policy, std::uint64_t seed = 0,
              std::uint32_t max_steps = 1000, double epsilon = 0.1);

/// One line per step: state, the strategy's memory and value, robot action, human response,
/// cost so far; then how the play ended (the text of `solve --rollout`).
std::string format_rollout(const game::Arena& arena, const game::ExplicitGame& game,
                           const Play& play);

/// Statistics of N rollouts against one human type (`solve --simulate N`): the mean cost
/// of the plays that completed the task (within the strategy's budget, if it has one: a
/// play past it is a loss) and the success rate, each with the half-width of
/// its 95% confidence interval (normal approximation; Wilson for the rate).
struct SimulationStats {
  HumanPolicy policy = HumanPolicy::adversarial;
  std::uint64_t runs = 0;
  std::uint64_t successes = 0;
  double success_rate = 0, success_rate_ci95 = 0;  ///< rate ± half-width
  /// Over the successful plays; nullopt when none succeeded.
  std::optional<double> mean_cost, mean_cost_ci95;
  std::uint64_t cut_off = 0;  ///< plays stopped at max_steps or by a cycle
};
/// N plays against `policy` (play i seeded by seed + i). A deterministic human against the
/// deterministic robot gives the same play every time: it is played once and counted N times.
SimulationStats simulate(const synth::Strategy& strategy, HumanPolicy policy, std::uint64_t runs,
                         std::uint64_t seed = 0, std::uint32_t max_steps = 1000,
                         double epsilon = 0.1);

/// Whether a human response matters: it raises the strategy's value above what passing
/// leads to (min-max: the robot's worst case), and by how much (kInf: the robot then
/// loses). Without a pass among the responses, against the lowest response.
struct ResponseEffect {
  bool matters = false;
  dd::Value by = 0;
};
std::vector<ResponseEffect> response_effects(std::span<const HumanOption> responses);

}  // namespace quasar::play
