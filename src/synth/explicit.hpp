// quasar::synth explicit engines — min-max, cooperative (min-min) and qualitative
// reachability on a game::ProductGame, exactly as REFERENCE-SEMANTICS.md §5.1 and §2.6.
//
// Algorithms:
// - value_iteration (the reference oracle): synchronous (Jacobi) iteration,
//   W_0 = 0 on accepting states and ∞ elsewhere, W_{k+1} = min(W_k, min_a Q_k(a)), stopping
//   at the first k with W_k = W_{k-1}; iterations() = k. A state is re-evaluated only when a
//   successor changed in the previous sweep, which computes exactly the same W_k sequence.
//   Qualitative: Win_0 = accepting, Win_{j+1} = Win_j ∪ CPre(Win_j); stops at the first j with
//   the initial state in Win_j, or at the first j with Win_j = Win_{j-1}; iterations() = j.
// - dijkstra (faster; needs costs ≥ 0): a Dijkstra-like sweep over choices (min-max: a
//   choice becomes ready when all its responses are settled; cooperative: when the first one
//   is). Same values; iterations() is not the reference's count and is reported as 0.
//
// Optimal operators: with all costs ≥ 1, the reference's σ: every choice a with
// Q*(a) = W*(p) (Q at the fixed point), ascending by operator index — the first one is the
// deterministic tie-break (lowest operator index; the reference picks at random, §5.3).
// With zero-cost choices present, only choices that attained W*(p) in the sweep where p got
// its final value are kept (following them cannot cycle).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/limits.hpp"
#include "game/explicit_game.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

enum class ExplicitAlgorithm { value_iteration, dijkstra };

struct ExplicitOptions {
  ExplicitAlgorithm algorithm = ExplicitAlgorithm::value_iteration;
  Deadline deadline;
  Progress* progress = nullptr;  ///< not owned; may be null
};

/// Per-product-state result of an explicit engine.
struct ProductValues {
  std::vector<dd::Value> value;  ///< W* per product state (qualitative: 0 or kInf)
  std::uint32_t iterations = 0;
  /// Optimal choices (indices into graph.choice_op) per state, CSR: [opt_begin[p], opt_begin[p+1]).
  std::vector<std::uint32_t> opt_begin;
  std::vector<std::uint32_t> opt_choice;
};

/// Solves on the product graph only (no state names). Throws Error(time_limit) on deadline.
ProductValues solve_product(const game::ProductGame& product, Objective objective,
                            const ExplicitOptions& options = {});

/// The explicit engine's Solution: values and optimal operators per product state, looked up
/// by game-state variable values and DFA state.
class ExplicitSolution : public Solution {
 public:
  ExplicitSolution(std::shared_ptr<const game::ExplicitGame> game,
                   std::shared_ptr<const game::ProductGame> product, Objective objective,
                   ProductValues values, ExplicitAlgorithm algorithm);

  Objective objective() const override { return objective_; }
  dd::Value initial_value() const override;
  std::uint32_t iterations() const override { return values_.iterations; }
  /// kInf for product states that are not in the (reachable) product.
  dd::Value value(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const override;
  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                         std::uint32_t dfa_state) const override;
  EngineStats engine_stats() const override;

  // Index-level access (product state indices of product()).
  const game::ProductGame& product() const { return *product_; }
  const game::ExplicitGame& game() const { return *game_; }
  const ProductValues& values() const { return values_; }
  /// Product state index of (state values, dfa state), or -1 if absent.
  std::int64_t find(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const;
  /// Optimal choices at product state p (indices into product().graph choices).
  std::span<const std::uint32_t> optimal_choices(std::uint32_t p) const;

 private:
  std::shared_ptr<const game::ExplicitGame> game_;
  std::shared_ptr<const game::ProductGame> product_;
  Objective objective_;
  ProductValues values_;
  ExplicitAlgorithm algorithm_;
  game::StateIndex states_;                                         // values -> game state
  std::unordered_map<std::uint64_t, std::uint32_t> product_state_;  // (game, DFA) -> p
};

/// Convenience: solve and wrap.
std::unique_ptr<ExplicitSolution> solve_explicit(std::shared_ptr<const game::ExplicitGame> game,
                                                 std::shared_ptr<const game::ProductGame> product,
                                                 Objective objective,
                                                 const ExplicitOptions& options = {});

}  // namespace quasar::synth
