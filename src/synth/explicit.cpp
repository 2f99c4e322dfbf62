// Explicit engines: see explicit.hpp for the semantics. Values use saturating arithmetic
// with dd::kInf as +infinity.
#include "synth/explicit.hpp"

#include <algorithm>
#include <queue>
#include <utility>

#include "common/checked.hpp"
#include "common/error.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;
using game::GameGraph;

// Sums saturate (add_saturating): an overflowing choice is worse than every representable
// one; solve_product reports an overflow if a final value saturated.

void check_shape(const game::ProductGame& product) {
  const GameGraph& g = product.graph;
  const std::uint32_t n = g.num_states();
  if (product.accepting.size() != n || g.resp_begin.size() != std::size_t(g.num_choices()) + 1 ||
      g.choice_cost.size() != g.num_choices() || (n > 0 && g.initial >= n))
    throw Error(ErrorKind::usage, "synth: malformed product game (array sizes disagree)");
}

bool has_zero_cost(const GameGraph& g) {
  return std::any_of(g.choice_cost.begin(), g.choice_cost.end(), [](std::int64_t c) {
    if (c < 0) throw Error(ErrorKind::usage, "synth: negative action cost");
    return c == 0;
  });
}

Value q_value(const GameGraph& g, std::uint32_t c, const std::vector<Value>& w, bool adversarial) {
  Value m = adversarial ? 0 : kInf;
  for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
    const Value v = w[g.resp_target[r]];
    if (adversarial) {
      if (v == kInf) return kInf;
      m = std::max(m, v);
    } else {
      m = std::min(m, v);
    }
  }
  if (g.resp_begin[c] == g.resp_begin[c + 1]) return kInf;  // no successor: cannot be played
  return add_saturating(g.choice_cost[c], m);
}

/// Synchronous value iteration (min-max or min-min), frontier-driven.
ProductValues value_iteration(const game::ProductGame& product, bool adversarial,
                              const ExplicitOptions& opt) {
  const GameGraph& g = product.graph;
  const std::uint32_t n = g.num_states();
  const game::ReverseEdges rev = game::reverse_edges(g);
  const bool zero_cost = has_zero_cost(g);
  ProductValues out;
  std::vector<Value>& w = out.value;
  w.assign(n, kInf);
  std::vector<std::uint32_t> best(zero_cost ? n : 0, UINT32_MAX);
  std::vector<std::uint32_t> changed;
  for (std::uint32_t p = 0; p < n; ++p)
    if (product.accepting[p]) {
      w[p] = 0;
      changed.push_back(p);
    }
  std::uint32_t k = 0;
  std::vector<std::uint8_t> mark(n, 0);
  std::vector<std::uint32_t> cand;
  std::vector<std::pair<std::uint32_t, Value>> updates;
  if (opt.progress) opt.progress->phase("value iteration");
  while (!changed.empty()) {
    opt.deadline.check("value iteration");
    cand.clear();
    for (std::uint32_t t : changed)
      for (std::uint32_t i = rev.begin[t]; i < rev.begin[t + 1]; ++i) {
        const std::uint32_t s = rev.choice_state[rev.choice[i]];
        if (!mark[s] && !product.accepting[s]) {
          mark[s] = 1;
          cand.push_back(s);
        }
      }
    updates.clear();
    std::size_t done = 0;
    for (std::uint32_t s : cand) {
      mark[s] = 0;
      Value bestq = kInf;
      std::uint32_t bestc = UINT32_MAX;
      for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
        const Value q = q_value(g, c, w, adversarial);
        if (q < bestq || (q == bestq && q != kInf && g.choice_op[c] < g.choice_op[bestc])) {
          bestq = q;
          bestc = c;
        }
      }
      if (bestq < w[s]) {
        updates.emplace_back(s, bestq);
        if (zero_cost) best[s] = bestc;
      }
      if ((++done & 0xfff) == 0) opt.deadline.check("value iteration");
    }
    ++k;  // W_k computed
    changed.clear();
    for (auto [s, v] : updates) {
      w[s] = v;
      changed.push_back(s);
    }
    if (opt.progress) opt.progress->step(k, 0);
  }
  out.iterations = k;

  // Optimal choices.
  out.opt_begin.assign(std::size_t(n) + 1, 0);
  std::vector<std::uint32_t> tmp;
  for (std::uint32_t s = 0; s < n; ++s) {
    tmp.clear();
    if (!product.accepting[s] && w[s] != kInf) {
      if (zero_cost) {
        tmp.push_back(best[s]);
      } else {
        for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
          if (q_value(g, c, w, adversarial) == w[s]) tmp.push_back(c);
      }
      std::sort(tmp.begin(), tmp.end(),
                [&](std::uint32_t a, std::uint32_t b) { return g.choice_op[a] < g.choice_op[b]; });
    }
    out.opt_choice.insert(out.opt_choice.end(), tmp.begin(), tmp.end());
    out.opt_begin[s + 1] = std::uint32_t(out.opt_choice.size());
  }
  return out;
}

/// Layered attractor for the qualitative game (§2.6), with per-choice counters.
ProductValues attractor(const game::ProductGame& product, const ExplicitOptions& opt) {
  const GameGraph& g = product.graph;
  const std::uint32_t n = g.num_states();
  const game::ReverseEdges rev = game::reverse_edges(g);
  constexpr std::uint32_t kNever = UINT32_MAX;
  std::vector<std::uint32_t> layer(n, kNever);  // layer at which the state joined Win
  std::vector<std::uint32_t> missing(g.num_choices());
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    missing[c] = g.resp_begin[c + 1] - g.resp_begin[c];
  std::vector<std::uint32_t> frontier, next;
  for (std::uint32_t p = 0; p < n; ++p)
    if (product.accepting[p]) {
      layer[p] = 0;
      frontier.push_back(p);
    }
  if (opt.progress) opt.progress->phase("attractor");
  std::uint32_t j = 0;
  const bool has_init = n > 0;
  while (true) {
    opt.deadline.check("attractor");
    if (has_init && layer[g.initial] != kNever) break;  // initial state winning at layer j
    if (frontier.empty()) break;                        // Win_j = Win_{j-1} (j > 0), or empty
    next.clear();
    for (std::uint32_t t : frontier)
      for (std::uint32_t i = rev.begin[t]; i < rev.begin[t + 1]; ++i) {
        const std::uint32_t c = rev.choice[i];
        if (--missing[c] == 0) {
          const std::uint32_t s = rev.choice_state[c];
          if (layer[s] == kNever) {
            layer[s] = j + 1;
            next.push_back(s);
          }
        }
      }
    ++j;
    frontier.swap(next);
    if (frontier.empty()) break;  // Win_j = Win_{j-1}
    if (opt.progress) opt.progress->step(j, 0);
  }
  // With no accepting state at all, W_0 = W_{-1}: the reference counts 0 layers.
  ProductValues out;
  out.iterations = j;
  out.value.assign(n, kInf);
  out.opt_begin.assign(std::size_t(n) + 1, 0);
  for (std::uint32_t s = 0; s < n; ++s) {
    if (layer[s] != kNever) out.value[s] = 0;
    if (layer[s] != kNever && layer[s] > 0) {
      const std::size_t first = out.opt_choice.size();
      for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
        bool ok = g.resp_begin[c] < g.resp_begin[c + 1];
        for (std::uint32_t r = g.resp_begin[c]; ok && r < g.resp_begin[c + 1]; ++r)
          ok = layer[g.resp_target[r]] < layer[s];
        if (ok) out.opt_choice.push_back(c);
      }
      std::sort(out.opt_choice.begin() + first, out.opt_choice.end(),
                [&](std::uint32_t a, std::uint32_t b) { return g.choice_op[a] < g.choice_op[b]; });
    }
    out.opt_begin[s + 1] = std::uint32_t(out.opt_choice.size());
  }
  return out;
}

/// Dijkstra-like solver (costs ≥ 0). Min-max: a choice is ready once all its responses are
/// settled; cooperative: once the first is.
ProductValues dijkstra(const game::ProductGame& product, bool adversarial,
                       const ExplicitOptions& opt) {
  const GameGraph& g = product.graph;
  const std::uint32_t n = g.num_states();
  const game::ReverseEdges rev = game::reverse_edges(g);
  has_zero_cost(g);  // rejects negative costs
  std::vector<std::uint32_t> remaining(g.num_choices());
  for (std::uint32_t c = 0; c < g.num_choices(); ++c)
    remaining[c] = adversarial ? g.resp_begin[c + 1] - g.resp_begin[c] : 1;
  std::vector<Value> worst(g.num_choices(), 0);
  ProductValues out;
  out.value.assign(n, kInf);
  std::vector<std::uint8_t> settled(n, 0);
  // Settle order matters for optimal choices with zero costs: remember the choice that fired.
  std::vector<std::uint32_t> via(n, UINT32_MAX);
  using Item = std::pair<Value, std::uint64_t>;  // (value, op << 32 | state)... see below
  std::priority_queue<std::pair<Value, std::uint64_t>, std::vector<Item>, std::greater<Item>> heap;
  // Heap items carry (value, choice+1) so that ties settle via the lowest choice index.
  for (std::uint32_t p = 0; p < n; ++p)
    if (product.accepting[p]) heap.emplace(0, (std::uint64_t(p) << 32));
  if (opt.progress) opt.progress->phase("dijkstra");
  std::size_t pops = 0;
  while (!heap.empty()) {
    auto [v, item] = heap.top();
    heap.pop();
    const std::uint32_t p = std::uint32_t(item >> 32);
    const std::uint32_t c1 = std::uint32_t(item & 0xffffffffu);
    if (settled[p]) continue;
    if ((++pops & 0xfff) == 0) opt.deadline.check("dijkstra");
    settled[p] = 1;
    out.value[p] = v;
    if (c1 > 0) via[p] = c1 - 1;
    for (std::uint32_t i = rev.begin[p]; i < rev.begin[p + 1]; ++i) {
      const std::uint32_t c = rev.choice[i];
      if (remaining[c] == 0) continue;
      worst[c] = std::max(worst[c], v);
      if (--remaining[c] == 0) {
        const std::uint32_t s = rev.choice_state[c];
        if (!settled[s] && !product.accepting[s])
          heap.emplace(add_saturating(g.choice_cost[c], worst[c]),
                       (std::uint64_t(s) << 32) | (c + 1));
      }
    }
  }
  const bool zero_cost = has_zero_cost(g);
  out.opt_begin.assign(std::size_t(n) + 1, 0);
  std::vector<std::uint32_t> tmp;
  for (std::uint32_t s = 0; s < n; ++s) {
    tmp.clear();
    if (!product.accepting[s] && out.value[s] != kInf) {
      if (zero_cost) {
        tmp.push_back(via[s]);
      } else {
        for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
          if (q_value(g, c, out.value, adversarial) == out.value[s]) tmp.push_back(c);
      }
      std::sort(tmp.begin(), tmp.end(),
                [&](std::uint32_t a, std::uint32_t b) { return g.choice_op[a] < g.choice_op[b]; });
    }
    out.opt_choice.insert(out.opt_choice.end(), tmp.begin(), tmp.end());
    out.opt_begin[s + 1] = std::uint32_t(out.opt_choice.size());
  }
  out.iterations = 0;
  return out;
}

}  // namespace

ProductValues solve_product(const game::ProductGame& product, Objective objective,
                            const ExplicitOptions& options) {
  check_shape(product);
  if (objective == Objective::regret)
    throw Error(ErrorKind::usage, "synth: regret games are solved by synth/regret.hpp");
  if (settings::is_admissible(objective))
    throw Error(ErrorKind::usage,
                "synth: admissible objectives are solved by synth/admissible.hpp");
  if (objective == Objective::qual) return attractor(product, options);
  const bool adversarial = objective == Objective::minmax;
  ProductValues out = options.algorithm == ExplicitAlgorithm::dijkstra
                          ? dijkstra(product, adversarial, options)
                          : value_iteration(product, adversarial, options);
  // Only the initial value must be exact: states off the optimal plays may saturate.
  if (product.graph.num_states() > 0 && out.value[product.graph.initial] == kOverflowCost)
    throw value_overflow_error("explicit engine");
  return out;
}

ExplicitSolution::ExplicitSolution(std::shared_ptr<const game::ExplicitGame> game,
                                   std::shared_ptr<const game::ProductGame> product,
                                   Objective objective, ProductValues values,
                                   ExplicitAlgorithm algorithm)
    : game_(std::move(game)),
      product_(std::move(product)),
      objective_(objective),
      values_(std::move(values)),
      algorithm_(algorithm),
      states_(*game_) {
  const std::uint32_t n = product_->graph.num_states();
  if (values_.value.size() != n || product_->game_state.size() != n ||
      product_->dfa_state.size() != n)
    throw Error(ErrorKind::usage, "synth: values do not match the product game");
  product_state_.reserve(n);
  for (std::uint32_t p = 0; p < n; ++p)
    product_state_.emplace(std::uint64_t(product_->game_state[p]) << 32 | product_->dfa_state[p],
                           p);
}

std::int64_t ExplicitSolution::find(std::span<const std::uint32_t> state,
                                    std::uint32_t dfa_state) const {
  const std::int64_t s = states_.find(state);
  if (s < 0) return -1;
  auto it = product_state_.find(std::uint64_t(s) << 32 | dfa_state);
  return it == product_state_.end() ? -1 : std::int64_t(it->second);
}

dd::Value ExplicitSolution::initial_value() const {
  if (product_->graph.num_states() == 0) return kInf;
  return values_.value[product_->graph.initial];
}

dd::Value ExplicitSolution::value(std::span<const std::uint32_t> state,
                                  std::uint32_t dfa_state) const {
  const std::int64_t p = find(state, dfa_state);
  return p < 0 ? kInf : values_.value[std::size_t(p)];
}

std::span<const std::uint32_t> ExplicitSolution::optimal_choices(std::uint32_t p) const {
  return {values_.opt_choice.data() + values_.opt_begin[p],
          values_.opt_choice.data() + values_.opt_begin[p + 1]};
}

std::vector<std::uint32_t> ExplicitSolution::optimal_ops(std::span<const std::uint32_t> state,
                                                         std::uint32_t dfa_state) const {
  const std::int64_t p = find(state, dfa_state);
  std::vector<std::uint32_t> ops;
  if (p < 0) return ops;
  for (std::uint32_t c : optimal_choices(std::uint32_t(p)))
    ops.push_back(product_->graph.choice_op[c]);
  return ops;
}

EngineStats ExplicitSolution::engine_stats() const {
  EngineStats st;
  st.product_states = product_->graph.num_states();
  st.product_edges = product_->graph.num_edges();
  st.dijkstra = algorithm_ == ExplicitAlgorithm::dijkstra ? 1u : 0u;
  return st;
}

std::unique_ptr<ExplicitSolution> solve_explicit(std::shared_ptr<const game::ExplicitGame> game,
                                                 std::shared_ptr<const game::ProductGame> product,
                                                 Objective objective,
                                                 const ExplicitOptions& options) {
  ProductValues vals = solve_product(*product, objective, options);
  const ExplicitAlgorithm alg =
      objective == Objective::qual ? ExplicitAlgorithm::value_iteration : options.algorithm;
  return std::make_unique<ExplicitSolution>(std::move(game), std::move(product), objective,
                                            std::move(vals), alg);
}

}  // namespace quasar::synth
