// The stochastic strategy checker (see stochastic_check.hpp). Deliberately independent of
// stochastic.cpp: its own distribution of the human's responses, its own chain, its own
// linear algebra.
#include "synth/stochastic_check.hpp"

#include <map>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"
#include "game/arena.hpp"

namespace quasar::synth {
namespace {

using Outcomes = std::map<std::uint32_t, Rational>;  // target -> probability

/// The distribution after robot choice c, from the definition (docs/semantics.md §8).
Outcomes responses(const game::ProductGame& product, const game::Arena& arena,
                   const HumanDistribution& human, std::uint32_t c) {
  const game::GameGraph& g = product.graph;
  Rational weights;
  std::uint32_t passes = 0;
  for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
    if (g.resp_op[r] == game::kNoMove)
      ++passes;
    else
      weights += human.weight_of(arena.task.operators[g.resp_op[r]].name);
  }
  Outcomes out;
  for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
    Rational p;
    if (g.resp_op[r] == game::kNoMove) {
      p = weights.is_zero() ? Rational(1) : Rational(1) - human.intervention;
    } else if (!weights.is_zero()) {
      const Rational w = human.weight_of(arena.task.operators[g.resp_op[r]].name);
      p = (passes ? human.intervention : Rational(1)) * w / weights;
    }
    if (!p.is_zero()) out[g.resp_target[r]] += p;
  }
  return out;
}

struct Chain {
  std::vector<std::uint32_t> states;  ///< product states, initial first
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  std::vector<std::vector<std::pair<std::uint32_t, Rational>>> next;  ///< local targets
  std::vector<std::int64_t> cost;
  std::vector<std::uint8_t> goal;
};

/// The chain σ induces from the initial state; "" or the reason it is not a strategy.
std::string induced_chain(const game::ProductGame& product, const game::Arena& arena,
                          const HumanDistribution& human, const std::vector<std::uint32_t>& sigma,
                          Chain& ch, const Deadline& deadline) {
  auto add = [&](std::uint32_t s) {
    auto [it, fresh] = ch.local.emplace(s, std::uint32_t(ch.states.size()));
    if (fresh) ch.states.push_back(s);
    return it->second;
  };
  add(product.graph.initial);
  for (std::size_t i = 0; i < ch.states.size(); ++i) {
    if ((i & 255) == 255) deadline.check("the stochastic strategy check");
    const std::uint32_t s = ch.states[i];
    ch.next.emplace_back();
    ch.goal.push_back(product.accepting[s]);
    ch.cost.push_back(0);
    if (product.accepting[s]) continue;
    if (product.graph.choice_begin[s] == product.graph.choice_begin[s + 1])
      continue;  // stuck: no finish
    const std::uint32_t c = s < sigma.size() ? sigma[s] : kNoChoice;
    if (c < product.graph.choice_begin[s] || c >= product.graph.choice_begin[s + 1])
      return "the strategy has no valid choice at reachable product state " + std::to_string(s);
    ch.cost[i] = product.graph.choice_cost[c];
    for (const auto& [t, p] : responses(product, arena, human, c)) {
      const std::uint32_t j = add(t);
      ch.next[i].emplace_back(j, p);
    }
  }
  return "";
}

/// Local states from which the chain reaches a goal.
std::vector<std::uint8_t> reaches_goal(const Chain& ch) {
  const std::size_t n = ch.states.size();
  std::vector<std::vector<std::uint32_t>> pred(n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (const auto& e : ch.next[i]) pred[e.first].push_back(i);
  std::vector<std::uint8_t> in(n, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i < n; ++i)
    if (ch.goal[i]) {
      in[i] = 1;
      stack.push_back(i);
    }
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (std::uint32_t s : pred[t])
      if (!in[s]) {
        in[s] = 1;
        stack.push_back(s);
      }
  }
  return in;
}

/// Dense Gauss-Jordan on (I - A) x = b over the `unknown` local states; x of the others is
/// given. Returns the solution for local state 0 (the initial one).
Rational dense_solve(const Chain& ch, const std::vector<std::uint8_t>& unknown,
                     const std::vector<Rational>& fixed, bool costs, const Deadline& deadline) {
  std::vector<std::uint32_t> var(ch.states.size(), kNoChoice);
  std::uint32_t k = 0;
  for (std::uint32_t i = 0; i < ch.states.size(); ++i)
    if (unknown[i]) var[i] = k++;
  if (!unknown[0]) return fixed[0];
  std::vector<std::vector<Rational>> a(k, std::vector<Rational>(k + 1));
  for (std::uint32_t i = 0; i < ch.states.size(); ++i) {
    if (!unknown[i]) continue;
    auto& row = a[var[i]];
    row[var[i]] += Rational(1);
    if (costs) row[k] += Rational(ch.cost[i]);
    for (const auto& [j, p] : ch.next[i]) {
      if (unknown[j])
        row[var[j]] -= p;
      else
        row[k] += p * fixed[j];
    }
  }
  for (std::uint32_t col = 0; col < k; ++col) {
    deadline.check("the stochastic strategy check");
    std::uint32_t piv = col;
    while (piv < k && a[piv][col].is_zero()) ++piv;
    if (piv == k) throw Error(ErrorKind::internal, "stochastic checker: singular chain");
    std::swap(a[piv], a[col]);
    const Rational inv = Rational(1) / a[col][col];
    for (std::uint32_t j = col; j <= k; ++j) a[col][j] *= inv;
    for (std::uint32_t r = 0; r < k; ++r) {
      if (r == col || a[r][col].is_zero()) continue;
      const Rational f = a[r][col];
      for (std::uint32_t j = col; j <= k; ++j)
        if (!a[col][j].is_zero()) a[r][j] -= f * a[col][j];
    }
  }
  return a[var[0]][k];
}

std::string fail_value(const char* what, const Rational& got, const Rational& want) {
  return std::string(what) + " of the strategy is " + got.to_string() +
         " on its chain, but the engine reports " + want.to_string();
}

}  // namespace

StochasticCheck check_expected(const game::ProductGame& product, const game::Arena& arena,
                               const HumanDistribution& human, const ExpectedResult& res,
                               const Deadline& deadline) {
  StochasticCheck out;
  Chain ch;
  if (std::string why = induced_chain(product, arena, human, res.strategy, ch, deadline);
      !why.empty()) {
    out.message = why;
    return out;
  }
  out.chain_states = ch.states.size();
  const bool expected = res.initial_almost_sure;
  const std::vector<std::uint8_t> reach = reaches_goal(ch);
  std::vector<std::uint8_t> unknown(ch.states.size(), 0);
  std::vector<Rational> fixed(ch.states.size());
  for (std::uint32_t i = 0; i < ch.states.size(); ++i) {
    if (expected && !reach[i]) {
      out.message = "the strategy does not finish with probability 1: product state " +
                    std::to_string(ch.states[i]) + " is reachable and cannot reach the task";
      return out;
    }
    if (ch.goal[i])
      fixed[i] = expected ? Rational(0) : Rational(1);
    else
      unknown[i] = reach[i];
  }
  const Rational& claimed = expected ? res.value() : res.max_probability();
  const char* what = expected ? "the expected energy" : "the probability to finish";
  if (ch.states.size() <= kDenseLimit) {
    const Rational got = dense_solve(ch, unknown, fixed, expected, deadline);
    out.recomputed = true;
    if (got != claimed) {
      out.message = fail_value(what, got, claimed);
      return out;
    }
    out.ok = true;
    out.message = std::string(what) + " " + got.to_string() + " recomputed on the " +
                  std::to_string(ch.states.size()) + "-state chain by Gauss-Jordan elimination";
    return out;
  }
  // Large chain: the engine's vector must satisfy the chain's equations exactly.
  const std::vector<Rational>& x = expected ? res.expected : res.probability;
  for (std::uint32_t i = 0; i < ch.states.size(); ++i) {
    if ((i & 255) == 255) deadline.check("the stochastic strategy check");
    Rational rhs = ch.goal[i] ? fixed[i] : expected ? Rational(ch.cost[i]) : Rational(0);
    if (!ch.goal[i] && !reach[i]) rhs = Rational(0);
    if (!ch.goal[i] && reach[i])
      for (const auto& [j, p] : ch.next[i]) rhs += p * x.at(ch.states[j]);
    if (rhs != x.at(ch.states[i])) {
      out.message = std::string(what) + ": product state " + std::to_string(ch.states[i]) +
                    " has " + x.at(ch.states[i]).to_string() + " but its chain equation gives " +
                    rhs.to_string();
      return out;
    }
  }
  out.ok = true;
  out.message = std::string(what) + " " + claimed.to_string() + ": the " +
                std::to_string(ch.states.size()) +
                "-state chain's equations hold exactly for the engine's values (unique solution)";
  return out;
}

StochasticCheck check_budget(const game::ProductGame& product, const game::Arena& arena,
                             const HumanDistribution& human, const BudgetResult& res,
                             const Deadline& deadline) {
  StochasticCheck out;
  out.recomputed = true;
  // mass[e][s]: probability of being at s having spent e, under the strategy.
  std::vector<std::map<std::uint32_t, Rational>> mass(std::size_t(res.budget) + 1);
  mass[0][product.graph.initial] = Rational(1);
  Rational finished;
  for (std::int64_t e = 0; e <= res.budget; ++e) {
    deadline.check("the stochastic strategy check");
    for (const auto& [s, p] : mass[std::size_t(e)]) {
      ++out.chain_states;
      if (product.accepting[s]) {
        finished += p;
        continue;
      }
      const std::uint32_t c = res.strategy.at(res.index(s, e));
      if (c == kNoChoice) continue;  // the strategy gives up here
      if (c < product.graph.choice_begin[s] || c >= product.graph.choice_begin[s + 1]) {
        out.message = "the strategy's choice at product state " + std::to_string(s) +
                      " is not one of its choices";
        return out;
      }
      const std::int64_t after = e + product.graph.choice_cost[c];
      if (product.graph.choice_cost[c] < 1 || after > res.budget) continue;  // out of budget: lost
      for (const auto& [t, q] : responses(product, arena, human, c))
        mass[std::size_t(after)][t] += p * q;
    }
    mass[std::size_t(e)].clear();
  }
  if (finished != res.value()) {
    out.message = fail_value("the probability to finish within the budget", finished, res.value());
    return out;
  }
  out.ok = true;
  out.message = "the probability to finish within " + std::to_string(res.budget) + ", " +
                finished.to_string() +
                ", recomputed by pushing the probability mass forward over " +
                std::to_string(out.chain_states) + " (state, energy) positions";
  return out;
}

}  // namespace quasar::synth
