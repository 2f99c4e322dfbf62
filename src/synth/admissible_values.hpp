// Internal to the admissible engines: the values the local characterisation reads at a
// position (state v, cost so far k) of the budget-unrolled game, all totals (k included),
// B + 1 = a loss. Two backends compute them (admissible.hpp): `unrolled` (value iteration
// on the unrolled graph, the oracle) and `fast` (Dijkstra on the game, no unrolling).
#pragma once

#include <cstdint>
#include <memory>

#include "synth/admissible.hpp"

namespace quasar::synth::admissible_detail {

class BudgetValues {
 public:
  virtual ~BudgetValues() = default;
  /// Adversarial (min-max) value.
  virtual std::int64_t aval(std::uint32_t v, std::int64_t k) const = 0;
  /// Cooperative value; for admissible-winning, among strategies that win within B.
  virtual std::int64_t cval(std::uint32_t v, std::int64_t k) const = 0;
  /// acVal = aVal: every worst-case optimal strategy from here gets exactly aVal against
  /// every human (for a loss: the cooperative value is a loss too).
  virtual bool exact(std::uint32_t v, std::int64_t k) const = 0;
  /// The cooperative value of (initial, 0) over every strategy (for admissible-winning too);
  /// B + 1 if above B.
  virtual std::int64_t plain_coop_start(const game::TurnGame& game) const;
  std::uint64_t iterations_adversarial = 0, iterations_cooperative = 0;
  std::int64_t resolved_budget = 0;  ///< B
};

/// Values with cval restricted to winning strategies when `winning_coop`; the budget is
/// budget_of(the unbounded min-max value of the start, nullopt if infinite).
std::unique_ptr<BudgetValues> fast_values(
    const game::TurnGame& game,
    const std::function<std::int64_t(std::optional<std::int64_t>)>& budget_of, bool winning_coop,
    const Deadline& deadline);
/// The same from given unbounded min-max and cooperative values per state (kNoValue =
/// unreachable), e.g. a symbolic engine's.
std::unique_ptr<BudgetValues> given_values(
    const game::TurnGame& game, std::vector<std::int64_t> aval, std::vector<std::int64_t> cval,
    const std::function<std::int64_t(std::optional<std::int64_t>)>& budget_of, bool winning_coop,
    const Deadline& deadline);
std::unique_ptr<BudgetValues> unrolled_values(const game::TurnGame& game, std::int64_t budget,
                                              bool winning_coop, const Deadline& deadline);

/// Unbounded min-max (adversarial) and cooperative values per state by Dijkstra; kNoValue
/// where the target cannot be reached. `settled` counts the settled states.
inline constexpr std::int64_t kNoValue = INT64_MAX;
std::vector<std::int64_t> minmax_values(const game::TurnGame& game, std::uint64_t* settled);
std::vector<std::int64_t> coop_values(const game::TurnGame& game, std::uint64_t* settled);
/// The same on the game restricted to the edges e with keep[e] (a human state's value is
/// over its kept edges only; none kept: kNoValue).
std::vector<std::int64_t> restricted_values(const game::TurnGame& game, bool adversarial,
                                            const std::vector<std::uint8_t>& keep);

}  // namespace quasar::synth::admissible_detail
