// quasar::synth independent strategy checker.
//
// Replays a memoryless strategy against every human response from the initial product
// state, using only the reachable game graph (game::ExplicitGame), the task's DFA and the
// propositions' meaning — its own product exploration (labels evaluated here, DFA stepped by
// DfaView::step), its own outcome-graph analysis, no code shared with the solvers. It works
// for strategies from any engine: the strategy is a function of (state values, DFA state).
//
// Checks, by objective:
// - minmax: from every reachable state of the outcome the task is reached (no dead end: the
//   strategy names an enabled robot operator everywhere outside the accepting states; no
//   cycle), and the worst-case cost of the outcome equals the claimed value. With
//   all_optimal, every optimal operator the strategy lists is followed (robot choices are
//   treated as nondeterministic) and the worst case over all of them must match.
// - coop: the cheapest play of the outcome (the human cooperating) costs the claimed value.
// - qual: as minmax without the cost comparison.
// - certify_optimal (minmax/coop, needs the state values): every state of the reachable
//   product (all robot choices) satisfies V(p) ≤ c(a) + max_h V(p') (coop: min_h) for every
//   enabled a, V = 0 on accepting states. With costs ≥ 1 this makes V a lower bound on the
//   true value, so together with the replay the claimed initial value is optimal.
// - a claimed value of ∞ (no winning strategy) is confirmed by an independent attractor
//   (worklist with per-choice counters) over the reachable product: the initial state must
//   not be winning.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/arena.hpp"
#include "game/explicit_game.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

/// Robot operators (indices into task.operators) the strategy allows at a product state;
/// the first is the deterministic choice. Empty = no move.
using StrategyFn =
    std::function<std::vector<std::uint32_t>(std::span<const std::uint32_t>, std::uint32_t)>;
/// Claimed value of a product state (for certify_optimal).
using ValueFn = std::function<dd::Value(std::span<const std::uint32_t>, std::uint32_t)>;

struct CheckOptions {
  bool all_optimal = false;
  bool certify_optimal = true;
  Deadline deadline;
};

struct CheckResult {
  bool ok = false;
  std::string message;  ///< why it failed, or a one-line summary
  dd::Value claimed = dd::kInf;
  dd::Value achieved = dd::kInf;  ///< worst-case (minmax/qual) or best-case (coop) cost
  std::uint64_t outcome_states = 0;
  std::uint64_t product_states = 0;  ///< explored for certification / losing proofs
  bool optimality_certified = false;
};

/// The game the checker replays on: the reachable game graph and the task's DFA (its
/// propositions resolved to task facts; see game::dfa_view).
struct CheckGame {
  const game::ExplicitGame& game;
  const game::DfaView& dfa;
};

CheckResult check_strategy(const CheckGame& g, Objective objective, dd::Value claimed,
                           const StrategyFn& strategy, const ValueFn& values,
                           const CheckOptions& options = {});

/// Checks a Solution's own strategy (optimal_ops; first one, or all with all_optimal)
/// against its initial_value(), certifying with its value().
CheckResult check_solution(const CheckGame& g, const Solution& solution,
                           const CheckOptions& options = {});

}  // namespace quasar::synth
