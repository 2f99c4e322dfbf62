// quasar::synth — the strategy contract: what every solved objective offers to a play,
// whatever the engine and whatever memory the strategy needs (docs/design.md "The strategy
// contract").
//
// A position is a product state (game state of the reachable explicit game, DFA state)
// plus the strategy's memory. A strategy answers, at a position: its value, the robot
// actions it allows (in preference order: the first is the deterministic choice), and the
// successor positions after a robot action and each human response. Memoryless min-max /
// cooperative / qualitative strategies are the case of an empty memory; regret's memory
// is (u, b), the utility and the best alternative so far; an admissible strategy's is
// (cost so far, least open promise, lock) plus the position of its permissive strategy.
//
// Rollouts, interactive play, the outcome graph, the strategy writers and the façade are
// written once against this contract (play/, io/strategy_writer, quasar/).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dd/dd.hpp"
#include "game/explicit_game.hpp"
#include "game/turn_game.hpp"
#include "synth/admissible.hpp"
#include "synth/regret.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

/// A strategy's memory: up to four integers whose meaning the strategy names
/// (Strategy::memory_names names the shown ones, in order; words past them are internal).
/// dd::kInf in a shown word means "none" (JSON null, text "inf").
struct Memory {
  std::array<std::int64_t, 4> word{};
  bool operator==(const Memory&) const = default;
};

struct Position {
  std::uint32_t game_state = 0;
  std::uint32_t dfa_state = 0;
  Memory memory;
  bool operator==(const Position&) const = default;
};

/// Hash of a position (for the outcome graph and the cycle check of a play).
struct PositionHash {
  std::size_t operator()(const Position& p) const;
};

/// A human response to a robot action: pass (human_op = game::kNoMove) or a human operator,
/// the position it leads to and the strategy's value there.
struct Successor {
  std::uint32_t human_op = game::kNoMove;
  Position to;
  dd::Value value = dd::kInf;
};

/// A robot action enabled at a position.
struct Action {
  std::uint32_t op = 0;  ///< index into task.operators
  std::int64_t cost = 0;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual Objective objective() const = 0;
  virtual const game::ExplicitGame& game() const = 0;
  /// Names of the memory words a position shows ({} for memoryless strategies).
  virtual std::vector<std::string> memory_names() const { return {}; }
  /// True when every allowed action is the strategy's (a permissive strategy: admissible
  /// objectives); false when the allowed actions are equally optimal alternatives.
  virtual bool permissive() const { return false; }
  virtual Position initial() const = 0;
  virtual bool accepting(const Position& p) const = 0;
  /// The strategy's value at p (min-max / cooperative: cost still to pay; qualitative: 0;
  /// regret: the regret value; admissible: the adversarial value still to pay within the
  /// budget). kInf: the robot cannot guarantee the task from p.
  virtual dd::Value value(const Position& p) const = 0;
  /// The robot actions the strategy allows at p, in preference order (the first is the
  /// deterministic choice). Empty at accepting positions and where the strategy gives up.
  virtual std::vector<std::uint32_t> allowed(const Position& p) const = 0;
  /// Every enabled robot action at p, in the game graph's order (empty when accepting).
  virtual std::vector<Action> actions(const Position& p) const = 0;
  /// The successor positions after robot action `op` at p, one per human response, pass
  /// first (empty: op not enabled).
  virtual std::vector<Successor> successors(const Position& p, std::uint32_t op) const = 0;
  /// σ(p, op): the value of playing an action of cost `cost` whose successors are `succ`
  /// (min-max: cost + the worst successor value; cooperative: cost + the best; qualitative
  /// and regret: the worst).
  virtual dd::Value action_value(std::int64_t cost, std::span<const Successor> succ) const = 0;
  /// A number the strategy attaches to an action (regret: its best alternative), named by
  /// action_note_name(); nullopt when it has none.
  virtual std::optional<dd::Value> action_note(const Position&, std::uint32_t) const {
    return std::nullopt;
  }
  virtual const char* action_note_name() const { return nullptr; }
  /// Why the strategy allows nothing at a non-accepting position (for a play's end).
  virtual std::string stuck_reason() const = 0;
  /// The budget B plays are held to (regret, admissible objectives); nullopt for none.
  virtual std::optional<dd::Value> budget() const { return std::nullopt; }
  /// How allowed() orders the actions (the tie-break a deterministic play follows).
  virtual std::string tie_break() const { return "lowest operator index"; }
};

/// The strategy of a min-max / cooperative / qualitative Solution (empty memory; allowed =
/// the optimal operators, ascending). Keeps references: game, dfa and solution must
/// outlive it. Error(usage) for an empty game or an incomplete DFA view.
std::unique_ptr<Strategy> solution_strategy(const game::ExplicitGame& game,
                                            const game::DfaView& dfa, const Solution& solution);

/// The regret strategy (memory u, b; the successor's b is min(b, ba(action)); positions
/// beyond the budget are worth kInf). Keeps references like solution_strategy.
std::unique_ptr<Strategy> regret_strategy(const game::ExplicitGame& game, const game::DfaView& dfa,
                                          const RegretSolution& solution);

/// The permissive strategy of an admissible objective solved on the product's turn game
/// (game::product_turn_game(product)): positions carry the permissive strategy's memory;
/// allowed = its allowed robot actions, least cooperative total first (then lowest operator
/// index); the memory update takes the first successor position the strategy lists.
/// Keeps references to every argument.
std::unique_ptr<Strategy> admissible_strategy(const game::ExplicitGame& game,
                                              const game::DfaView& dfa,
                                              const game::ProductGame& product,
                                              const game::TurnGame& turn_game,
                                              const AdmissibleResult& result);

}  // namespace quasar::synth
