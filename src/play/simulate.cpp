// Sampled plays of stochastic strategies (see simulate.hpp).
#include "play/simulate.hpp"

#include <cmath>
#include <random>

namespace quasar::play {
namespace {

/// One outcome (index) of choice c, drawn with the MDP's probabilities.
std::uint32_t draw_outcome(const synth::StochasticMdp& m, const std::vector<double>& prob,
                           std::uint32_t c, std::mt19937_64& rng) {
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  double acc = 0;
  const std::uint32_t last = m.out_begin[c + 1] - 1;
  for (std::uint32_t o = m.out_begin[c]; o < last; ++o) {
    acc += prob[o];
    if (u < acc) return o;
  }
  return last;
}

std::uint32_t draw(const synth::StochasticMdp& m, const std::vector<double>& prob, std::uint32_t c,
                   std::mt19937_64& rng) {
  return m.out_target[draw_outcome(m, prob, c, rng)];
}

class Tally {
 public:
  void finished(double energy) {
    ++n_;
    sum_ += energy;
    sq_ += energy * energy;
  }
  Simulation result(std::uint64_t plays, std::uint64_t cut) const {
    Simulation s;
    s.plays = plays;
    s.successes = n_;
    s.cut = cut;
    if (n_ > 0) {
      s.mean_energy = sum_ / double(n_);
      const double var = n_ > 1 ? std::max(0.0, (sq_ - sum_ * s.mean_energy) / double(n_ - 1)) : 0;
      const double half = 1.96 * std::sqrt(var / double(n_));
      s.energy_ci = {s.mean_energy - half, s.mean_energy + half};
    }
    if (plays > 0) {
      const double p = double(n_) / double(plays), z = 1.96, n = double(plays);
      s.success_rate = p;
      const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
      const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
      s.success_ci = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
      // At 0 or 1 the interval ends there exactly (rounding could miss it by an ulp).
      if (n_ == 0) s.success_ci.low = 0;
      if (n_ == plays) s.success_ci.high = 1;
    }
    return s;
  }

 private:
  std::uint64_t n_ = 0;
  double sum_ = 0, sq_ = 0;
};

std::vector<double> probabilities(const synth::StochasticMdp& m) {
  std::vector<double> p(m.out_prob.size());
  for (std::size_t o = 0; o < p.size(); ++o) p[o] = m.out_prob[o].to_double();
  return p;
}

}  // namespace

Simulation simulate_expected(const synth::StochasticMdp& m, const synth::ExpectedResult& r,
                             const SimulateOptions& opt) {
  const std::vector<double> prob = probabilities(m);
  std::mt19937_64 rng(opt.seed);
  Tally tally;
  std::uint64_t cut = 0;
  for (std::uint64_t play = 0; play < opt.plays; ++play) {
    std::uint32_t s = m.initial;
    double energy = 0;
    std::uint32_t steps = 0;
    while (!m.goal[s] && r.strategy[s] != synth::kNoChoice && steps < opt.max_steps) {
      const std::uint32_t c = r.strategy[s];
      energy += double(m.choice_cost[c]);
      s = draw(m, prob, c, rng);
      ++steps;
    }
    if (m.goal[s])
      tally.finished(energy);
    else if (steps == opt.max_steps)
      ++cut;
  }
  return tally.result(opt.plays, cut);
}

Simulation simulate_budget(const synth::StochasticMdp& m, const synth::BudgetResult& r,
                           const SimulateOptions& opt) {
  const std::vector<double> prob = probabilities(m);
  std::mt19937_64 rng(opt.seed);
  Tally tally;
  for (std::uint64_t play = 0; play < opt.plays; ++play) {
    std::uint32_t s = m.initial;
    std::int64_t spent = 0;
    for (;;) {
      if (m.goal[s]) {
        tally.finished(double(spent));
        break;
      }
      const std::uint32_t c = r.strategy[r.index(s, spent)];
      if (c == synth::kNoChoice || spent + m.choice_cost[c] > r.budget) break;
      spent += m.choice_cost[c];
      s = draw(m, prob, c, rng);
    }
  }
  return tally.result(opt.plays, 0);
}

SampledPlay sample_play(const synth::StochasticMdp& m, const synth::ExpectedResult* expected,
                        const synth::BudgetResult* budget, std::uint64_t seed,
                        std::uint32_t max_steps) {
  const std::vector<double> prob = probabilities(m);
  std::mt19937_64 rng(seed);
  SampledPlay play;
  std::uint32_t s = m.initial;
  std::int64_t spent = 0;
  while (!m.goal[s]) {
    if (play.steps.size() >= max_steps) {
      play.cut = true;
      break;
    }
    const std::uint32_t c =
        expected ? expected->strategy[s] : budget->strategy[budget->index(s, spent)];
    if (c == synth::kNoChoice || (budget && spent + m.choice_cost[c] > budget->budget)) break;
    const std::uint32_t o = draw_outcome(m, prob, c, rng);
    play.steps.push_back({s, spent, c, o});
    spent += m.choice_cost[c];
    s = m.out_target[o];
  }
  play.end = s;
  play.spent = spent;
  play.finished = m.goal[s] != 0;
  return play;
}

}  // namespace quasar::play
