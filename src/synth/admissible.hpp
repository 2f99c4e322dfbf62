// quasar::synth admissible, admissible-winning and best-effort strategies on turn-based
// graph games (game::TurnGame) with a budget B (docs/semantics.md "Admissible and
// best-effort strategies" states the definitions and the characterisation used here).
//
// The result is a permissive strategy over positions = (state, cost so far, memory):
// at each position the robot actions (edges) it allows and, per action, the successor
// positions. This header is the strategy contract the code-shape issue (issue 19: solver
// registry + strategy contract) has not landed yet; it is written so that a registry can
// hold one row per backend below.
//
// What the permissive strategy promises (tested against brute force in
// tests/synth/admissible_test.cpp): for every history h of the budget-unrolled game, the
// robot actions allowed at the positions h can be in (a history can be in several: the
// memory update is a choice, see AdmissiblePosition) are exactly the actions σ(h) of the admissible
// strategies σ consistent with h (admissible-winning: of the admissible-winning ones).
// A strategy that only follows allowed actions need not be admissible (it may keep a
// promise open forever); the union of the admissible strategies' actions is what is exact.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "common/limits.hpp"
#include "game/turn_game.hpp"

namespace quasar::synth {

enum class AdmissibleObjective { admissible, admissible_winning, best_effort };
/// unrolled: the reference oracle — values by value iteration on the budget-unrolled
/// graph (state, cost so far), following the definitions. fast: min-max and cooperative
/// values by Dijkstra on the game itself (value at (v, k) = k + value(v), capped at B),
/// the exactness test by one backward search; admissible-winning still unrolls its
/// budget-restricted cooperative value.
enum class AdmissibleBackend { unrolled, fast };
/// plain: the admissible objectives as defined with the budget. refined (objective
/// admissible only): the ordering of admissible strategies of arXiv 2410.04573, without a
/// budget — winning-cooperative where the task can be forced, else safe-admissible where
/// the robot can keep the task possible, else hopeful-admissible (docs/semantics.md §8).
enum class AdmissibleRanking { plain, refined };
/// The regions of the refined ranking (per state).
enum class RefinedRegion : std::uint8_t { winning, safe, hopeful, losing };

struct AdmissibleOptions {
  AdmissibleObjective objective = AdmissibleObjective::admissible;
  AdmissibleBackend backend = AdmissibleBackend::fast;
  AdmissibleRanking ranking = AdmissibleRanking::plain;
  std::int64_t budget = 0;  ///< B >= 0 (ignored by the refined ranking)
  /// When set, B = budget_of(min budget) instead of `budget`, the min budget (the
  /// unbounded min-max value of the start, nullopt if the robot cannot always finish)
  /// taken from the engine's own values — no separate sweep over the game.
  std::function<std::int64_t(std::optional<std::int64_t>)> budget_of;
  /// best_effort: true = qualitative (any move keeping the region's promise), false =
  /// quantitative (the least-cost such moves).
  bool qualitative = false;
  /// Count the budget-unrolled graph (unrolled_states / unrolled_edges): a search over
  /// every (state, cost <= B), which the engines themselves do not need.
  bool count_unrolled = true;
  Deadline deadline;
};

/// A position of the permissive strategy. Values are totals (cost so far included);
/// B + 1 stands for a loss. Memory (admissible objectives only; best-effort is memoryless
/// over (state, cost)):
/// - lock = false: `promise` is the least adversarial value seen along the history whose
///   promise is still open — the play must stay able to finish cooperatively below it
///   (B + 2 = no open promise);
/// - lock = true: the strategy has committed to a worst-case optimal play whose every
///   outcome is exactly the adversarial value of the position.
struct AdmissiblePosition {
  std::uint32_t state = 0;
  std::int64_t cost = 0;
  std::int64_t promise = 0;
  bool lock = false;
  bool operator==(const AdmissiblePosition&) const = default;
};

struct AllowedMove {
  std::uint32_t edge = 0;  ///< index into game.edge_dst
  /// Successor positions (indices into PermissiveStrategy::positions); empty when the move
  /// ends the play past the budget.
  std::vector<std::uint32_t> successors;
};

/// Positions reachable from the initial one (index 0) along allowed moves and every human
/// move. Robot positions list their allowed moves; human positions list every edge.
/// Positions at a target or past the budget have no moves.
struct PermissiveStrategy {
  std::vector<AdmissiblePosition> positions;
  std::vector<std::vector<AllowedMove>> moves;  ///< per position
  std::uint64_t num_allowed() const;            ///< Σ moves over robot positions
};

struct AdmissibleResult {
  AdmissibleObjective objective{};
  AdmissibleRanking ranking = AdmissibleRanking::plain;
  /// The refined ranking has no budget: kRefinedBudget here (no value is capped by it).
  std::int64_t budget = 0;
  std::optional<std::int64_t> value;       ///< adversarial value at the start, if <= B
  std::optional<std::int64_t> coop_value;  ///< cooperative value at the start, if <= B
  /// admissible_winning: false when no strategy wins within B (then the strategy is empty).
  bool exists = true;
  PermissiveStrategy strategy;
  /// Sizes of the budget-unrolled graph (state, cost <= B) reachable from the start
  /// (when options.count_unrolled).
  std::optional<std::uint64_t> unrolled_states, unrolled_edges;
  /// Value sweeps (unrolled) or settled states (fast) of the adversarial and cooperative
  /// computations.
  std::uint64_t iterations_adversarial = 0, iterations_cooperative = 0;
  /// Refined ranking: the region of every state (empty otherwise).
  std::vector<RefinedRegion> regions;
};

/// The budget a refined result carries: larger than any total cost quasar accepts.
inline constexpr std::int64_t kRefinedBudget = std::int64_t(1) << 50;

/// Min-max value of the initial state without a budget (the least budget within which
/// the robot can always finish), or nullopt if it cannot.
std::optional<std::int64_t> min_budget(const game::TurnGame& game);
/// Cooperative value of the initial state (no budget), or nullopt.
std::optional<std::int64_t> cooperative_value(const game::TurnGame& game);

/// Error(usage) for a negative budget, or the refined ranking with another objective than
/// admissible; Error(time_limit) on the deadline; Error(internal)
/// if a value would overflow.
AdmissibleResult solve_admissible(const game::TurnGame& game, const AdmissibleOptions& options);

/// The same (plain ranking, fast rules) from given unbounded min-max and cooperative values
/// per state (admissible_detail::kNoValue = the target cannot be reached): the symbolic
/// engine computes them on decision diagrams.
AdmissibleResult solve_admissible_with_values(const game::TurnGame& game,
                                              const AdmissibleOptions& options,
                                              std::vector<std::int64_t> aval,
                                              std::vector<std::int64_t> cval);

/// For each state: the successor states allowed at some reachable robot position of it
/// (memory projected away), ascending, without duplicates; empty for human states.
std::vector<std::vector<std::uint32_t>> allowed_by_state(const game::TurnGame& game,
                                                         const PermissiveStrategy& strategy);

}  // namespace quasar::synth
