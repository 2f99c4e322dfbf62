// quasar::synth stochastic checker — recomputes the value of an emitted stochastic
// strategy on the Markov chain it induces, by methods that share no code with the engine
// (stochastic.cpp): the chain is rebuilt from the product game and the human's
// distribution with its own probability arithmetic, the expected energy is solved by dense
// Gauss-Jordan elimination over the whole chain (or, beyond kDenseLimit states, the
// engine's per-state values are checked to satisfy the chain's equations exactly, which a
// chain that finishes almost surely admits for one vector only), and the budget-bounded
// probability is pushed forward as probability mass over (state, energy spent) instead of
// the engine's backward recursion.
#pragma once

#include <cstdint>
#include <string>

#include "common/limits.hpp"
#include "synth/stochastic.hpp"

namespace quasar::synth {

struct StochasticCheck {
  bool ok = false;
  std::string message;
  std::uint64_t chain_states = 0;  ///< states of the induced chain (positions for budgets)
  bool recomputed = false;         ///< solved from scratch (false: equations checked)
};

inline constexpr std::uint32_t kDenseLimit = 400;

/// Expected energy (initial state almost sure) or, otherwise, the probability to finish.
StochasticCheck check_expected(const game::ProductGame& product, const game::Arena& arena,
                               const HumanDistribution& human, const ExpectedResult& result,
                               const Deadline& deadline = {});

StochasticCheck check_budget(const game::ProductGame& product, const game::Arena& arena,
                             const HumanDistribution& human, const BudgetResult& result,
                             const Deadline& deadline = {});

}  // namespace quasar::synth
