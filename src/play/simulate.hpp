// quasar::play sampled plays of a stochastic strategy: the human is drawn from its
// distribution (synth::HumanDistribution, through the MDP's outcome probabilities), the
// robot follows the strategy. Reports the mean energy and the success rate with 95 %
// confidence intervals, to set beside the computed values.
//
// A minimal sampler for --simulate; a general human-policy interface (the strategy
// helper's sampled rollouts) can absorb it.
#pragma once

#include <cstdint>
#include <vector>

#include "synth/stochastic.hpp"

namespace quasar::play {

struct Interval {
  double low = 0, high = 0;
};

struct Simulation {
  std::uint64_t plays = 0;
  std::uint64_t successes = 0;  ///< finished the task (within the budget, for budgets)
  std::uint64_t cut = 0;        ///< stopped at max_steps without finishing
  double mean_energy = 0;       ///< over the finished plays
  Interval energy_ci;           ///< 95 %: mean ± 1.96 s / √n (normal approximation)
  double success_rate = 0;
  Interval success_ci;  ///< 95 % Wilson score interval
};

struct SimulateOptions {
  std::uint64_t plays = 10000;
  std::uint64_t seed = 0;
  std::uint32_t max_steps = 100000;  ///< per play
};

/// Plays of the expected-energy strategy (ExpectedResult::strategy, memoryless).
Simulation simulate_expected(const synth::StochasticMdp& mdp, const synth::ExpectedResult& result,
                             const SimulateOptions& options);

/// Plays of the budget strategy (its memory is the energy spent; a play that would exceed
/// the budget, or where the strategy has no choice, fails).
Simulation simulate_budget(const synth::StochasticMdp& mdp, const synth::BudgetResult& result,
                           const SimulateOptions& options);

/// One step of a sampled play: at product state `state` with energy `spent`, the robot's
/// product choice and the outcome drawn (its target and exact probability).
struct SampledStep {
  std::uint32_t state = 0;
  std::int64_t spent = 0;
  std::uint32_t choice = synth::kNoChoice;
  std::uint32_t outcome = 0;  ///< index into the MDP's outcomes
};

/// `--rollout sampled --seed S`: one play of the strategy (expected: `expected`; else the
/// budget strategy), the human drawn from the MDP. `end` is the last product state and
/// `spent` its energy; finished: it is a goal (within the budget).
struct SampledPlay {
  std::vector<SampledStep> steps;
  std::uint32_t end = 0;
  std::int64_t spent = 0;
  bool finished = false;
  bool cut = false;  ///< stopped at max_steps
};

SampledPlay sample_play(const synth::StochasticMdp& mdp, const synth::ExpectedResult* expected,
                        const synth::BudgetResult* budget, std::uint64_t seed,
                        std::uint32_t max_steps);

}  // namespace quasar::play
