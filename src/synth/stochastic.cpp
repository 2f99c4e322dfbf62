// The stochastic human's MDP and its two objectives (see stochastic.hpp).
//
// expected: (1) the almost-sure region (greatest fixed point: keep the states from which
// the goal is reachable using only choices that stay in the set); (2) a floating-point
// value iteration on it proposes a policy; (3) exact policy iteration: evaluate the policy
// exactly (strongly connected components of its chain in reverse topological order, each
// solved by exact elimination), switch a state only on a strict improvement, stop when
// none. With costs >= 0 a strict-improvement step from a policy that finishes almost
// surely yields one that does too (a closed class of the new policy would hold no switched
// state, so it was closed under the old one), and the final values satisfy Bellman's
// equation, so they are a lower bound for every almost-sure strategy: exact optimum.
// The greatest probability to finish uses the same iteration with rewards 0 (an excessive
// function dominates every strategy's probability).
#include "synth/stochastic.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.hpp"
#include "game/arena.hpp"
#include "synth/registry.hpp"

namespace quasar::synth {

void HumanDistribution::validate(const game::Arena& arena, const std::string& where) const {
  if (intervention < Rational(0) || intervention > Rational(1))
    throw Error(ErrorKind::usage, where +
                                      ": the intervention probability must lie in [0, 1] (got " +
                                      intervention.to_string() + ")");
  std::set<std::string> schemas;
  for (std::uint32_t op : arena.human_ops) schemas.insert(arena.task.operators[op].name);
  for (const auto& [name, w] : weights) {
    if (w < Rational(0))
      throw Error(ErrorKind::usage,
                  where + ": the weight of '" + name + "' is negative (" + w.to_string() + ")");
    if (schemas.count(name)) continue;
    std::string known;
    for (const auto& s : schemas) known += (known.empty() ? "" : ", ") + s;
    throw Error(ErrorKind::usage, where + ": '" + name +
                                      "' is not a human action of the world (human actions: " +
                                      (known.empty() ? "none" : known) + ")");
  }
}

Rational HumanDistribution::weight_of(const std::string& schema) const {
  const auto it = weights.find(schema);
  return it == weights.end() ? Rational(1) : it->second;
}

StochasticMdp stochastic_mdp(const game::ProductGame& product, const game::Arena& arena,
                             const HumanDistribution& human) {
  const game::GameGraph& g = product.graph;
  StochasticMdp m;
  m.initial = g.initial;
  m.goal = product.accepting;
  m.choice_begin = g.choice_begin;
  m.choice_cost = g.choice_cost;
  m.out_begin.reserve(g.num_choices() + 1);
  m.out_begin.push_back(0);
  std::vector<std::pair<std::uint32_t, Rational>> outs;
  for (std::uint32_t c = 0; c < g.num_choices(); ++c) {
    outs.clear();
    bool has_pass = false;
    Rational total;  // weight of the enabled interventions
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
      if (g.resp_op[r] == game::kNoMove)
        has_pass = true;
      else
        total += human.weight_of(arena.task.operators[g.resp_op[r]].name);
    }
    const bool intervene = !total.is_zero();
    const Rational pass = !intervene ? Rational(1)
                          : has_pass ? Rational(1) - human.intervention
                                     : Rational(0);
    const Rational share = !intervene ? Rational(0)
                           : has_pass ? human.intervention / total
                                      : Rational(1) / total;
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
      const Rational p = g.resp_op[r] == game::kNoMove
                             ? pass
                             : share * human.weight_of(arena.task.operators[g.resp_op[r]].name);
      if (!p.is_zero()) outs.emplace_back(g.resp_target[r], p);
    }
    if (outs.empty())
      throw Error(ErrorKind::internal, "stochastic human: a robot choice has no response");
    std::sort(outs.begin(), outs.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < outs.size(); ++i) {
      if (i > 0 && outs[i - 1].first == outs[i].first) {
        m.out_prob.back() += outs[i].second;  // two human moves to the same state
        continue;
      }
      m.out_target.push_back(outs[i].first);
      m.out_prob.push_back(outs[i].second);
    }
    m.out_begin.push_back(std::uint32_t(m.out_target.size()));
  }
  return m;
}

namespace {

/// Predecessor lists: for each state, the choices with an outcome there.
struct Predecessors {
  std::vector<std::uint32_t> begin, choice;
  std::vector<std::uint32_t> owner;  ///< state of each choice
};

Predecessors predecessors(const StochasticMdp& m) {
  Predecessors p;
  const std::uint32_t n = m.num_states();
  p.owner.resize(m.num_choices());
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t c = m.choice_begin[s]; c < m.choice_begin[s + 1]; ++c) p.owner[c] = s;
  p.begin.assign(n + 1, 0);
  for (std::uint32_t t : m.out_target) ++p.begin[t + 1];
  for (std::uint32_t s = 0; s < n; ++s) p.begin[s + 1] += p.begin[s];
  p.choice.resize(m.out_target.size());
  std::vector<std::uint32_t> fill(p.begin.begin(), p.begin.end() - 1);
  for (std::uint32_t c = 0; c < m.num_choices(); ++c)
    for (std::uint32_t o = m.out_begin[c]; o < m.out_begin[c + 1]; ++o)
      p.choice[fill[m.out_target[o]]++] = c;
  return p;
}

/// The states that reach a goal with positive probability using only the choices `use`
/// accepts, with a choice per state that moves one layer closer (the attractor strategy).
struct Attractor {
  std::vector<std::uint8_t> in;
  std::vector<std::uint32_t> choice;
};

template <class Use>
Attractor backward_reach(const StochasticMdp& m, const Predecessors& pred, Use use) {
  const std::uint32_t n = m.num_states();
  Attractor a;
  a.in.assign(n, 0);
  a.choice.assign(n, kNoChoice);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < n; ++s)
    if (m.goal[s]) {
      a.in[s] = 1;
      queue.push_back(s);
    }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t t = queue[head];
    for (std::uint32_t i = pred.begin[t]; i < pred.begin[t + 1]; ++i) {
      const std::uint32_t c = pred.choice[i];
      const std::uint32_t s = pred.owner[c];
      if (a.in[s] || !use(s, c)) continue;
      a.in[s] = 1;
      a.choice[s] = c;
      queue.push_back(s);
    }
  }
  return a;
}

Attractor positive_reach(const StochasticMdp& m, const Predecessors& pred,
                         const std::vector<std::uint8_t>& allowed) {
  return backward_reach(m, pred, [&](std::uint32_t, std::uint32_t c) { return allowed[c] != 0; });
}

/// Greatest fixed point: R = states; repeat { allowed = choices with every outcome in R;
/// R = positive_reach(allowed) ∩ R } until stable.
Attractor almost_sure_region(const StochasticMdp& m, const Predecessors& pred,
                             std::vector<std::uint8_t>& allowed, std::uint32_t& rounds,
                             const Deadline& deadline) {
  std::vector<std::uint8_t> region(m.num_states(), 1);
  allowed.assign(m.num_choices(), 1);
  for (rounds = 1;; ++rounds) {
    deadline.check("the almost-sure region");
    for (std::uint32_t c = 0; c < m.num_choices(); ++c) {
      bool stays = region[pred.owner[c]] != 0;
      for (std::uint32_t o = m.out_begin[c]; stays && o < m.out_begin[c + 1]; ++o)
        stays = region[m.out_target[o]] != 0;
      allowed[c] = stays;
    }
    Attractor a = positive_reach(m, pred, allowed);
    if (a.in == region) return a;
    region = a.in;
  }
}

/// Exact solution of x = r + P_σ x on the states marked `unknown` (every other state's
/// value is given in x). Tarjan's algorithm yields the strongly connected components of
/// σ's chain sinks first, so each component sees its successors solved; a component is
/// solved by exact elimination (its matrix I - A is a non-singular M-matrix when σ leaves
/// it with positive probability, so no pivot vanishes).
class ChainSolver {
 public:
  ChainSolver(const StochasticMdp& m, const std::vector<std::uint32_t>& sigma,
              const std::vector<std::uint8_t>& unknown, const Deadline& deadline)
      : m_(m), sigma_(sigma), unknown_(unknown), deadline_(deadline) {}

  /// reward[s] per unknown state (the chosen choice's cost, or 0).
  void solve(const std::vector<Rational>& reward, std::vector<Rational>& x) {
    const std::uint32_t n = m_.num_states();
    index_.assign(n, kUnvisited);
    low_.assign(n, 0);
    on_stack_.assign(n, 0);
    for (std::uint32_t s = 0; s < n; ++s)
      if (unknown_[s] && index_[s] == kUnvisited) strongconnect(s, reward, x);
  }

 private:
  static constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();
  const StochasticMdp& m_;
  const std::vector<std::uint32_t>& sigma_;
  const std::vector<std::uint8_t>& unknown_;
  const Deadline& deadline_;
  std::vector<std::uint32_t> index_, low_, stack_;
  std::vector<std::uint8_t> on_stack_;
  std::uint32_t next_ = 0;

  std::uint32_t out_begin(std::uint32_t s) const { return m_.out_begin[sigma_[s]]; }
  std::uint32_t out_end(std::uint32_t s) const { return m_.out_begin[sigma_[s] + 1]; }

  void strongconnect(std::uint32_t root, const std::vector<Rational>& reward,
                     std::vector<Rational>& x) {
    // Iterative Tarjan: frames of (state, next outcome).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> frames{{root, out_begin(root)}};
    index_[root] = low_[root] = next_++;
    stack_.push_back(root);
    on_stack_[root] = 1;
    while (!frames.empty()) {
      auto& [s, o] = frames.back();
      if (o < out_end(s)) {
        const std::uint32_t t = m_.out_target[o++];
        if (!unknown_[t]) continue;
        if (index_[t] == kUnvisited) {
          index_[t] = low_[t] = next_++;
          stack_.push_back(t);
          on_stack_[t] = 1;
          frames.emplace_back(t, out_begin(t));
        } else if (on_stack_[t]) {
          low_[s] = std::min(low_[s], index_[t]);
        }
        continue;
      }
      const std::uint32_t done = s;
      frames.pop_back();
      if (!frames.empty())
        low_[frames.back().first] = std::min(low_[frames.back().first], low_[done]);
      if (low_[done] != index_[done]) continue;
      std::vector<std::uint32_t> component;
      std::uint32_t w = 0;
      do {
        w = stack_.back();
        stack_.pop_back();
        on_stack_[w] = 0;
        component.push_back(w);
      } while (w != done);
      solve_component(component, reward, x);
    }
  }

  void solve_component(const std::vector<std::uint32_t>& comp, const std::vector<Rational>& reward,
                       std::vector<Rational>& x);
};

using Row = std::vector<std::pair<std::uint32_t, Rational>>;  // (local column, coefficient)

/// row += f * other, both sorted by column, column `skip` dropped from the result.
void add_scaled(Row& row, const Rational& f, const Row& other, std::uint32_t skip) {
  Row out;
  out.reserve(row.size() + other.size());
  std::size_t i = 0, j = 0;
  while (i < row.size() || j < other.size()) {
    if (j == other.size() || (i < row.size() && row[i].first < other[j].first)) {
      if (row[i].first != skip) out.push_back(row[i]);
      ++i;
    } else if (i == row.size() || other[j].first < row[i].first) {
      if (other[j].first != skip) out.emplace_back(other[j].first, f * other[j].second);
      ++j;
    } else {
      Rational v = row[i].second + f * other[j].second;
      if (row[i].first != skip && !v.is_zero()) out.emplace_back(row[i].first, std::move(v));
      ++i;
      ++j;
    }
  }
  row.swap(out);
}

void ChainSolver::solve_component(const std::vector<std::uint32_t>& comp,
                                  const std::vector<Rational>& reward, std::vector<Rational>& x) {
  deadline_.check("the exact policy evaluation");
  const std::uint32_t k = std::uint32_t(comp.size());
  if (k == 1) {
    const std::uint32_t s = comp[0];
    Rational b = reward[s], self;
    for (std::uint32_t o = out_begin(s); o < out_end(s); ++o) {
      const std::uint32_t t = m_.out_target[o];
      if (t == s)
        self += m_.out_prob[o];
      else
        b += m_.out_prob[o] * x[t];
    }
    if (self == Rational(1))
      throw Error(ErrorKind::internal, "stochastic engine: a policy's chain never leaves a state");
    x[s] = b / (Rational(1) - self);
    return;
  }
  // Local rows: x_i = b_i + Σ_j a_ij x_j (j in the component).
  std::vector<std::uint32_t> local(k);
  for (std::uint32_t i = 0; i < k; ++i) index_[comp[i]] = kUnvisited - 1 - i;  // marks
  auto local_of = [&](std::uint32_t t) -> std::uint32_t {
    const std::uint32_t v = index_[t];
    return v >= kUnvisited - k && v < kUnvisited ? kUnvisited - 1 - v : kUnvisited;
  };
  std::vector<Rational> b(k);
  std::vector<Row> rows(k);
  std::vector<std::vector<std::uint32_t>> users(k);  // rows that have an entry in column j
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::uint32_t s = comp[i];
    b[i] = reward[s];
    for (std::uint32_t o = out_begin(s); o < out_end(s); ++o) {
      const std::uint32_t t = m_.out_target[o];
      const std::uint32_t j = local_of(t);
      if (j == kUnvisited)
        b[i] += m_.out_prob[o] * x[t];
      else
        rows[i].emplace_back(j, m_.out_prob[o]);
    }
    std::sort(rows[i].begin(), rows[i].end(),
              [](const auto& p, const auto& q) { return p.first < q.first; });
    for (const auto& e : rows[i]) users[e.first].push_back(i);
  }
  auto entry = [](const Row& row, std::uint32_t j) -> const Rational* {
    auto it = std::lower_bound(row.begin(), row.end(), j,
                               [](const auto& e, std::uint32_t v) { return e.first < v; });
    return it != row.end() && it->first == j ? &it->second : nullptr;
  };
  for (std::uint32_t p = 0; p < k; ++p) {
    // Row p: x_p (1 - a_pp) = b_p + Σ_{j != p} a_pj x_j.
    const Rational* diag = entry(rows[p], p);
    const Rational pivot = Rational(1) - (diag ? *diag : Rational(0));
    if (pivot.is_zero())
      throw Error(ErrorKind::internal, "stochastic engine: singular policy evaluation");
    Row normalized;
    for (const auto& [j, a] : rows[p])
      if (j != p) normalized.emplace_back(j, a / pivot);
    rows[p].swap(normalized);
    b[p] = b[p] / pivot;
    for (std::uint32_t i : users[p]) {
      if (i <= p) continue;
      const Rational* f = entry(rows[i], p);
      if (!f) continue;  // already folded in
      const Rational coef = *f;
      b[i] += coef * b[p];
      add_scaled(rows[i], coef, rows[p], p);
      for (const auto& e : rows[p])
        if (e.first > p) users[e.first].push_back(i);  // fill-in (duplicates are skipped)
    }
    if ((p & 63) == 63) deadline_.check("the exact policy evaluation");
  }
  std::vector<Rational> v(k);
  for (std::uint32_t p = k; p-- > 0;) {
    Rational sum = b[p];
    for (const auto& [j, a] : rows[p]) sum += a * v[j];  // j > p: solved
    v[p] = sum;
  }
  for (std::uint32_t i = 0; i < k; ++i) {
    x[comp[i]] = v[i];
    index_[comp[i]] = 0;  // visited
  }
}

Rational q_value(const StochasticMdp& m, std::uint32_t c, const std::vector<Rational>& x,
                 bool with_cost) {
  Rational q = with_cost ? Rational(m.choice_cost[c]) : Rational(0);
  for (std::uint32_t o = m.out_begin[c]; o < m.out_begin[c + 1]; ++o)
    if (!x[m.out_target[o]].is_zero()) q += m.out_prob[o] * x[m.out_target[o]];
  return q;
}

/// Floating-point value iteration (Gauss-Seidel) of the least expected energy on the
/// almost-sure choices: only proposes the first policy for the exact iteration.
std::vector<std::uint32_t> float_policy(const StochasticMdp& m, const Attractor& as,
                                        const std::vector<std::uint8_t>& allowed,
                                        const Deadline& deadline) {
  const std::uint32_t n = m.num_states();
  std::vector<double> prob(m.out_prob.size());
  for (std::size_t o = 0; o < prob.size(); ++o) prob[o] = m.out_prob[o].to_double();
  std::vector<double> v(n, 0.0);
  std::vector<std::uint32_t> sigma = as.choice;
  auto q = [&](std::uint32_t c) {
    double s = double(m.choice_cost[c]);
    for (std::uint32_t o = m.out_begin[c]; o < m.out_begin[c + 1]; ++o)
      s += prob[o] * v[m.out_target[o]];
    return s;
  };
  auto best_q = [&](std::uint32_t s) {
    double best = INFINITY;
    for (std::uint32_t c = m.choice_begin[s]; c < m.choice_begin[s + 1]; ++c)
      if (allowed[c]) best = std::min(best, q(c));
    return best;
  };
  for (int sweep = 0; sweep < 20000; ++sweep) {
    double change = 0;
    for (std::uint32_t s = 0; s < n; ++s) {
      if (!as.in[s] || m.goal[s]) continue;
      const double best = best_q(s);
      change = std::max(change, std::abs(best - v[s]) / (1.0 + std::abs(best)));
      v[s] = best;
    }
    if (change < 1e-12) break;
    if ((sweep & 15) == 15) deadline.check("the expected-energy iteration");
  }
  for (std::uint32_t s = 0; s < n; ++s) {
    if (!as.in[s] || m.goal[s]) continue;
    const double best = best_q(s);
    for (std::uint32_t c = m.choice_begin[s]; c < m.choice_begin[s + 1]; ++c)
      if (allowed[c] && q(c) <= best + 1e-9 * (1 + std::abs(best))) {
        sigma[s] = c;
        break;
      }
  }
  return sigma;
}

/// The states from which σ's chain reaches a goal (with positive probability, which on a
/// finite chain means with probability 1 when σ's outcomes stay among these states).
std::vector<std::uint8_t> chain_reaches_goal(const StochasticMdp& m, const Predecessors& pred,
                                             const std::vector<std::uint32_t>& sigma) {
  return backward_reach(m, pred, [&](std::uint32_t s, std::uint32_t c) { return sigma[s] == c; })
      .in;
}

/// Strict-improvement policy iteration. minimize: expected energy (rewards = costs, goal
/// 0); otherwise the probability to finish (rewards 0, goal 1, maximized). `unknown`
/// marks the states solved; σ must be defined on them.
std::uint32_t policy_iteration(const StochasticMdp& m, const Predecessors& pred,
                               const std::vector<std::uint8_t>& allowed,
                               const std::vector<std::uint8_t>& region, bool minimize,
                               std::vector<std::uint32_t>& sigma, std::vector<Rational>& x,
                               const Deadline& deadline) {
  const std::uint32_t n = m.num_states();
  std::uint32_t evaluations = 0;
  for (;;) {
    ++evaluations;
    std::vector<std::uint8_t> unknown(n, 0);
    std::vector<Rational> reward(n);
    const std::vector<std::uint8_t> reach =
        minimize ? std::vector<std::uint8_t>() : chain_reaches_goal(m, pred, sigma);
    x.assign(n, Rational(0));
    for (std::uint32_t s = 0; s < n; ++s) {
      if (m.goal[s]) {
        if (!minimize) x[s] = Rational(1);
        continue;
      }
      if (!region[s] || sigma[s] == kNoChoice || (!minimize && !reach[s])) continue;
      unknown[s] = 1;
      if (minimize) reward[s] = Rational(m.choice_cost[sigma[s]]);
    }
    ChainSolver(m, sigma, unknown, deadline).solve(reward, x);
    bool changed = false;
    for (std::uint32_t s = 0; s < n; ++s) {
      if (m.goal[s] || !region[s]) continue;
      std::uint32_t best_c = kNoChoice;
      Rational best = x[s];
      for (std::uint32_t c = m.choice_begin[s]; c < m.choice_begin[s + 1]; ++c) {
        if (!allowed[c] || c == sigma[s]) continue;
        const Rational q = q_value(m, c, x, minimize);
        if (minimize ? q < best : q > best) {
          best = q;
          best_c = c;
        }
      }
      if (best_c != kNoChoice) {
        sigma[s] = best_c;
        changed = true;
      }
    }
    if (!changed) return evaluations;
    deadline.check("the policy iteration");
  }
}

}  // namespace

ExpectedResult solve_expected(const StochasticMdp& m, const StochasticOptions& opt) {
  const std::uint32_t n = m.num_states();
  const Predecessors pred = predecessors(m);
  ExpectedResult r;
  r.initial = m.initial;
  std::vector<std::uint8_t> allowed;
  const Attractor as = almost_sure_region(m, pred, allowed, r.as_rounds, opt.deadline);
  r.almost_sure = as.in;
  r.initial_almost_sure = as.in[m.initial] != 0;
  // Expected energy on the almost-sure region, from the float policy if it finishes
  // almost surely, else from the attractor strategy (which does).
  std::vector<std::uint32_t> sigma =
      opt.proposal ? *opt.proposal : float_policy(m, as, allowed, opt.deadline);
  if (sigma.size() != n) throw Error(ErrorKind::internal, "solve_expected: proposal size");
  for (std::uint32_t s = 0; s < n; ++s)
    if (as.in[s] && !m.goal[s] && (sigma[s] == kNoChoice || !allowed[sigma[s]]))
      sigma[s] = as.choice[s];
  {
    const std::vector<std::uint8_t> reach = chain_reaches_goal(m, pred, sigma);
    for (std::uint32_t s = 0; s < n; ++s)
      if (as.in[s] && !reach[s]) {
        sigma = as.choice;
        break;
      }
  }
  r.policy_iterations =
      policy_iteration(m, pred, allowed, as.in, true, sigma, r.expected, opt.deadline);
  r.strategy = sigma;
  for (std::uint32_t s = 0; s < n; ++s)
    if (r.strategy[s] == kNoChoice && !m.goal[s] && m.choice_begin[s] < m.choice_begin[s + 1])
      r.strategy[s] = m.choice_begin[s];
  if (r.initial_almost_sure) {
    r.probability.assign(n, Rational(0));
    for (std::uint32_t s = 0; s < n; ++s)
      if (as.in[s]) r.probability[s] = Rational(1);
    return r;
  }
  // No almost-sure strategy from the start: the greatest probability to finish, over
  // every choice, from the attractor strategy (every state that can finish is solved).
  const std::vector<std::uint8_t> every(m.num_choices(), 1);
  const Attractor pos = positive_reach(m, pred, every);
  std::vector<std::uint32_t> psigma = pos.choice;
  for (std::uint32_t s = 0; s < n; ++s)
    if (as.in[s]) psigma[s] = sigma[s];  // finishes surely there: start at probability 1
  r.policy_iterations +=
      policy_iteration(m, pred, every, pos.in, false, psigma, r.probability, opt.deadline);
  // Where the best probability is 1 the expected-energy strategy stays; elsewhere the
  // probability's.
  for (std::uint32_t s = 0; s < n; ++s)
    if (!as.in[s]) r.strategy[s] = psigma[s];
  // Where nothing helps any choice is as good: the first (a strategy is total).
  for (std::uint32_t s = 0; s < n; ++s)
    if (r.strategy[s] == kNoChoice && !m.goal[s] && m.choice_begin[s] < m.choice_begin[s + 1])
      r.strategy[s] = m.choice_begin[s];
  return r;
}

BudgetResult solve_budget_probability(const StochasticMdp& m, std::int64_t budget,
                                      const StochasticOptions& opt) {
  if (budget < 0)
    throw Error(ErrorKind::usage, "--budget " + std::to_string(budget) + " is negative");
  for (std::uint32_t c = 0; c < m.num_choices(); ++c)
    if (m.choice_cost[c] <= 0)
      throw Error(ErrorKind::usage,
                  "--objective probability needs every robot action to cost at least 1 (a "
                  "reachable robot action costs " +
                      std::to_string(m.choice_cost[c]) +
                      ", so the budget would not bound the play); use --objective expected");
  const std::uint64_t cells = std::uint64_t(m.num_states()) * std::uint64_t(budget + 1);
  if (cells > (std::uint64_t(1) << 31))
    throw Error(ErrorKind::memory_limit,
                "--objective probability: " + std::to_string(m.num_states()) + " states x " +
                    std::to_string(budget + 1) +
                    " energy levels exceed 2^31 positions; lower the budget");
  BudgetResult r;
  r.budget = budget;
  r.initial = m.initial;
  r.probability.assign(cells, Rational(0));
  r.strategy.assign(cells, kNoChoice);
  // Spent energy e from B down to 0: (s, e) needs (t, e + cost) with cost >= 1, done.
  for (std::int64_t e = budget; e >= 0; --e) {
    opt.deadline.check("the budget-bounded probability");
    for (std::uint32_t s = 0; s < m.num_states(); ++s) {
      const std::size_t at = r.index(s, e);
      if (m.goal[s]) {
        r.probability[at] = Rational(1);
        continue;
      }
      for (std::uint32_t c = m.choice_begin[s]; c < m.choice_begin[s + 1]; ++c) {
        const std::int64_t after = e + m.choice_cost[c];
        if (after > budget) continue;
        Rational q;
        for (std::uint32_t o = m.out_begin[c]; o < m.out_begin[c + 1]; ++o) {
          const Rational& y = r.probability[r.index(m.out_target[o], after)];
          if (!y.is_zero()) q += m.out_prob[o] * y;
        }
        if (r.strategy[at] == kNoChoice || q > r.probability[at]) {
          r.probability[at] = q;
          r.strategy[at] = c;
        }
      }
    }
  }
  return r;
}

void stochastic_product_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  if (!s.human) throw Error(ErrorKind::internal, "stochastic row: no human distribution");
  PhaseTimer t(out.times, "product", nullptr);  // build_product reports its own phase
  game::ExploreOptions eo;
  eo.deadline = s.deadline;
  eo.progress = s.progress;
  out.product = std::make_shared<game::ProductGame>(game::build_product(*in.game, in.dfa_view, eo));
  out.mdp = std::make_shared<StochasticMdp>(stochastic_mdp(*out.product, in.arena, *s.human));
}

void solve_stochastic_expected(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  stochastic_product_row(in, s, out);
  PhaseTimer t(out.times, "solve", s.progress);
  out.expected = solve_expected(*out.mdp, StochasticOptions{s.deadline});
}

void solve_stochastic_budget(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  if (!s.budget.budget)
    throw Error(ErrorKind::usage, "--objective probability needs --budget B (the energy budget)");
  stochastic_product_row(in, s, out);
  PhaseTimer t(out.times, "solve", s.progress);
  out.budget_probability =
      solve_budget_probability(*out.mdp, *s.budget.budget, StochasticOptions{s.deadline});
}

}  // namespace quasar::synth
