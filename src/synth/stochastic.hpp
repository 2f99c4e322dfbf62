// quasar::synth stochastic human — the product game with a human who acts with known
// probabilities is a Markov decision process (the robot is the only one choosing). Two
// objectives on it (docs/semantics.md §8):
//  - expected: the least expected energy to finish the task over the robot strategies
//    that finish it with probability 1 (exact policy iteration, exact linear solves);
//    when no strategy finishes almost surely, the greatest probability to finish;
//  - probability: the greatest probability to finish with energy <= B (the energy spent
//    is the strategy's memory; a finite-horizon computation on the budget-unrolled MDP).
// Every number is an exact Rational (common/rational.hpp): precision 0.
//
// Contract between the stochastic engine, its checker (stochastic_check.hpp), the
// sampler (play/simulate.hpp) and the CLI; the synth module owns this header.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "common/rational.hpp"
#include "game/explicit_game.hpp"

namespace quasar::synth {

/// The human's distribution at a human turn: it passes with probability 1 - P and
/// otherwise applies one of its enabled interventions, chosen in proportion to the weight
/// of its action schema (default weight 1). Without an enabled intervention (or with
/// weight 0 on all of them) it passes with probability 1; where the game has no pass (the
/// alternating model's robot has no action) the interventions share probability 1.
struct HumanDistribution {
  Rational intervention = Rational(1, 2);   ///< P, in [0, 1]
  std::map<std::string, Rational> weights;  ///< action schema (lower case) -> weight >= 0

  /// Error(usage) naming `where` when P is outside [0, 1], a weight is negative, or a
  /// weight names no human action schema of the arena.
  void validate(const game::Arena& arena, const std::string& where) const;
  Rational weight_of(const std::string& schema) const;
};

inline constexpr std::uint32_t kNoChoice = std::numeric_limits<std::uint32_t>::max();

/// The MDP: state p = product state p; choice c of state p = product choice c (same
/// indices as the ProductGame, so a strategy is a product choice per state); outcome o of
/// choice c = [out_begin[c], out_begin[c+1]): target out_target[o] with probability
/// out_prob[o] > 0, targets distinct and ascending, probabilities summing to 1.
struct StochasticMdp {
  std::uint32_t initial = 0;
  std::vector<std::uint8_t> goal;  ///< accepting product states (no choices)
  std::vector<std::uint32_t> choice_begin;
  std::vector<std::int64_t> choice_cost;
  std::vector<std::uint32_t> out_begin;
  std::vector<std::uint32_t> out_target;
  std::vector<Rational> out_prob;

  std::uint32_t num_states() const { return std::uint32_t(goal.size()); }
  std::uint32_t num_choices() const { return std::uint32_t(choice_cost.size()); }
};

/// The MDP of a product game under the stochastic human (the distribution validated).
StochasticMdp stochastic_mdp(const game::ProductGame& product, const game::Arena& arena,
                             const HumanDistribution& human);

struct StochasticOptions {
  Deadline deadline;
  /// expected: the first policy of the exact policy iteration (a product choice per state,
  /// e.g. the symbolic engine's); choices it gives that are not almost sure are replaced by
  /// the attractor's. Null: a floating-point value iteration proposes it.
  const std::vector<std::uint32_t>* proposal = nullptr;
};

/// What the symbolic engine (stochastic_symbolic.cpp) computed on decision diagrams, next
/// to the exact result it proposed to.
struct SymbolicStochasticReport {
  std::uint32_t region_rounds = 0;  ///< outer rounds of the BDD almost-sure fixed point
  std::uint32_t value_rounds = 0;   ///< ADD value-iteration rounds (probability: B + 1 levels)
  double almost_sure_states = 0;    ///< product states of the BDD almost-sure region
  /// The ADD fixed point at the start (scaled by 2^20, rounded down); nullopt: infinite.
  std::optional<Rational> lower_bound;
  /// The ADD model is the explicit MDP (P exact, uniform weights, distinct responses), so
  /// lower_bound <= value holds.
  bool exact_model = false;
  bool proposal_optimal = false;  ///< expected: the policy iteration kept the ADD's policy
};

/// --objective expected.
struct ExpectedResult {
  /// States from which some strategy finishes with probability 1.
  std::vector<std::uint8_t> almost_sure;
  bool initial_almost_sure = false;
  /// Per state: the least expected energy (almost-sure states; 0 elsewhere).
  std::vector<Rational> expected;
  /// Per state: the greatest probability to finish (computed when the initial state is not
  /// almost sure; then 1 on almost-sure states, and `strategy` maximizes it).
  std::vector<Rational> probability;
  /// Per state: the chosen product choice (kNoChoice at goals and where no choice helps).
  std::vector<std::uint32_t> strategy;
  std::uint32_t policy_iterations = 0;               ///< exact evaluations done
  std::uint32_t as_rounds = 0;                       ///< rounds of the almost-sure fixed point
  std::optional<SymbolicStochasticReport> symbolic;  ///< symbolic rows

  const Rational& value() const { return expected.at(initial); }
  const Rational& max_probability() const { return probability.at(initial); }
  std::uint32_t initial = 0;
};

ExpectedResult solve_expected(const StochasticMdp& mdp, const StochasticOptions& options = {});

/// --objective probability --budget B. Positions are (state, energy spent e <= B); the
/// tables are indexed state * (B + 1) + e.
struct BudgetResult {
  std::int64_t budget = 0;
  std::vector<Rational> probability;    ///< greatest probability to finish within B
  std::vector<std::uint32_t> strategy;  ///< product choice, or kNoChoice
  std::uint32_t initial = 0;
  std::optional<SymbolicStochasticReport> symbolic;  ///< symbolic rows

  std::size_t index(std::uint32_t state, std::int64_t spent) const {
    return std::size_t(state) * std::size_t(budget + 1) + std::size_t(spent);
  }
  const Rational& value() const { return probability.at(index(initial, 0)); }
};

/// Error(usage) when a reachable choice costs 0 (the budget would not bound the play:
/// the computation is finite-horizon only with costs >= 1) or B is negative; Error
/// (memory_limit) when the (state, energy) table would exceed 2^31 positions.
BudgetResult solve_budget_probability(const StochasticMdp& mdp, std::int64_t budget,
                                      const StochasticOptions& options = {});

// The registry's rows (synth/registry.hpp): the reachable product under settings.human as
// an MDP (SolveOutput::product, ::mdp), then solve_expected (::expected) or
// solve_budget_probability with settings.budget (::budget_probability).
struct SolveInput;
struct SolveSettings;
struct SolveOutput;
void solve_stochastic_expected(const SolveInput& in, const SolveSettings& s, SolveOutput& out);
void solve_stochastic_budget(const SolveInput& in, const SolveSettings& s, SolveOutput& out);
/// The product and MDP phase of the rows above (SolveOutput::product, ::mdp).
void stochastic_product_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out);
// The symbolic rows (stochastic_symbolic.cpp): decision diagrams propose, the exact
// computations above certify; SolveOutput::expected / ::budget_probability carry `symbolic`.
void solve_stochastic_symbolic_expected(const SolveInput& in, const SolveSettings& s,
                                        SolveOutput& out);
void solve_stochastic_symbolic_budget(const SolveInput& in, const SolveSettings& s,
                                      SolveOutput& out);

}  // namespace quasar::synth
