// quasar's own regret algorithm ("fast"): no graph of utility, no graph of best response.
//
// 1. cVal from the base game: with coop(p) the cooperative cost-to-go of product state p,
//    cVal(p, u, a) = u + c(a) + min_h coop(p'_h) when that is ≤ B (∞ otherwise), so
//    ba(p, u, a) = u + alt(p, a) (∞ beyond B) with alt(p, a) = min over the other actions a'
//    of c(a') + min_h coop(p'_h) — one number per product choice, independent of u.
// 2. Regret ≤ r along a play ⟺ its final utility is ≤ cap = min(B, b + r), where b only
//    decreases. With the slack σ = cap − u, one step with action a turns σ into
//    min(σ, alt(p, a) + r) − c(a), so the robot can keep regret ≤ r from (p, u, b) iff
//    min(B, b + r) − u ≥ E_r(p), where E_r is the min-max cost-to-go restricted to actions
//    whose guaranteed cost M_a = c(a) + max_h E_r(p'_h) satisfies M_a ≤ alt(p, a) + r.
//    E_r is one bucket-queue Dijkstra over the product (costs ≥ 1, values ≤ B); it only
//    shrinks as r grows, so the regret-game value of any (p, u, b) is the least r with the
//    inequality — a binary search over cached E_r tables.
// The counts of G^u / G^br are computed only on request (options.count_graphs), by the
// reference BFS of regret_common.cpp.
#include <algorithm>
#include <set>

#include "common/error.hpp"
#include "synth/explicit.hpp"
#include "synth/regret_internal.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;
using namespace regret_detail;

class FastRegretSolution : public RegretSolution {
 public:
  FastRegretSolution(std::shared_ptr<const game::ExplicitGame> game, game::ProductGame product,
                     std::uint32_t num_dfa, Deadline deadline)
      : game_(std::move(game)),
        product_(std::move(product)),
        index_(*game_, num_dfa),
        deadline_(deadline) {}

  RegretReport report_;
  std::shared_ptr<const game::ExplicitGame> game_;
  game::ProductGame product_;
  ProductIndex index_;
  Deadline deadline_;
  Value budget_ = 0;
  std::vector<Value> alt_;  // per product choice
  // Reverse edges of the product: target -> responses; response -> choice; choice -> state.
  game::ReverseEdges rev_;
  mutable std::vector<std::vector<Value>> e_;  // E_r per r (empty = not computed yet)

  std::vector<std::uint32_t> reach_of_;  // full-product index -> reachable product state

  const RegretReport& report() const override { return report_; }

  std::int64_t find(std::span<const std::uint32_t> state, std::uint32_t z) const {
    const std::int64_t full = index_.find(state, z);
    if (full < 0 || reach_of_[std::size_t(full)] == UINT32_MAX) return -1;
    return reach_of_[std::size_t(full)];
  }

  void prepare() { rev_ = game::reverse_edges(product_.graph); }

  /// E_r by a bucket-queue Dijkstra; values > B are ∞ (the slack never exceeds B).
  const std::vector<Value>& table(Value r) const {
    auto& e = e_[std::size_t(r)];
    if (!e.empty()) return e;
    deadline_.check("regret game");
    const game::GameGraph& g = product_.graph;
    const std::uint32_t n = g.num_states(), nc = g.num_choices();
    e.assign(n, kInf);
    std::vector<std::uint32_t> remaining(nc);
    std::vector<Value> worst(nc, 0);
    for (std::uint32_t c = 0; c < nc; ++c) remaining[c] = g.resp_begin[c + 1] - g.resp_begin[c];
    std::vector<std::vector<std::uint32_t>> bucket(std::size_t(budget_) + 1);
    for (std::uint32_t p = 0; p < n; ++p)
      if (product_.accepting[p]) bucket[0].push_back(p);
    for (Value v = 0; v <= budget_; ++v) {
      auto& B = bucket[std::size_t(v)];
      for (std::size_t i = 0; i < B.size(); ++i) {
        const std::uint32_t p = B[i];
        if (e[p] != kInf) continue;
        e[p] = v;
        for (const std::uint32_t c : rev_.choices_into(p)) {
          if (remaining[c] == 0) continue;
          worst[c] = std::max(worst[c], v);
          if (--remaining[c] != 0) continue;
          const Value m = g.choice_cost[c] + worst[c];
          const std::uint32_t s = rev_.choice_state[c];
          if (m > budget_ || e[s] != kInf || product_.accepting[s]) continue;
          if (alt_[c] != kInf && m > alt_[c] + r) continue;  // would raise the regret above r
          bucket[std::size_t(m)].push_back(s);
        }
      }
      std::vector<std::uint32_t>().swap(B);
    }
    return e;
  }

  Value value_at(std::uint32_t p, Value u, Value b) const {
    if (product_.accepting[p]) return u - std::min(u, b);
    if (u < 0 || u > budget_) return kInf;
    auto ok = [&](Value r) {
      const Value cap = b == kInf ? budget_ : std::min(budget_, b + r);
      return cap - u >= table(r)[p];
    };
    if (!ok(budget_)) return kInf;
    Value lo = 0, hi = budget_;  // ok(hi)
    while (lo < hi) {
      const Value mid = lo + (hi - lo) / 2;
      if (ok(mid))
        hi = mid;
      else
        lo = mid + 1;
    }
    return lo;
  }

  Value best_alternative_at(std::uint32_t c, Value u) const {
    if (alt_[c] == kInf) return kInf;
    const Value v = u + alt_[c];
    return v > budget_ ? kInf : v;
  }

  Value value(std::span<const std::uint32_t> state, std::uint32_t z, Value u,
              Value b) const override {
    if (report_.min_budget == kInf) return kInf;
    const std::int64_t p = find(state, z);
    return p < 0 ? kInf : value_at(std::uint32_t(p), u, b);
  }

  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state, std::uint32_t z,
                                         Value u, Value b) const override {
    std::vector<std::uint32_t> ops;
    if (report_.min_budget == kInf) return ops;
    const std::int64_t pi = find(state, z);
    if (pi < 0) return ops;
    const std::uint32_t p = std::uint32_t(pi);
    const Value w = value_at(p, u, b);
    if (w == kInf || product_.accepting[p]) return ops;
    const game::GameGraph& g = product_.graph;
    for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
      const Value u2 = u + g.choice_cost[c];
      if (u2 > budget_) continue;
      const Value b2 = std::min(b, best_alternative_at(c, u));
      Value q = 0;
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1] && q != kInf; ++r)
        q = std::max(q, value_at(g.resp_target[r], u2, b2));
      if (q == w) ops.push_back(g.choice_op[c]);
    }
    std::sort(ops.begin(), ops.end());
    return ops;
  }

  Value best_alternative(std::span<const std::uint32_t> state, std::uint32_t z, Value u,
                         std::uint32_t op) const override {
    if (report_.min_budget == kInf) return kInf;
    const std::int64_t p = find(state, z);
    if (p < 0) return kInf;
    const game::GameGraph& g = product_.graph;
    for (std::uint32_t c = g.choice_begin[std::size_t(p)]; c < g.choice_begin[std::size_t(p) + 1];
         ++c)
      if (g.choice_op[c] == op) return best_alternative_at(c, u);
    return kInf;
  }
};

}  // namespace

std::unique_ptr<RegretSolution> solve_regret_fast(const RegretInput& in, const RegretOptions& opt) {
  check_input(in, "the fast regret engine");
  const game::ExplicitGame& game = *in.game;
  game::ExploreOptions eo;
  eo.deadline = opt.deadline;
  auto sol = std::make_unique<FastRegretSolution>(
      in.game, game::build_product(game, in.dfa_view, eo), in.dfa_view.num_states, opt.deadline);
  const game::ProductGame& product = sol->product_;
  // Only the reachable product is built (half of S x Z on the IROS'23 instances).
  sol->reach_of_.assign(std::size_t(game.graph.num_states()) * in.dfa_view.num_states, UINT32_MAX);
  for (std::uint32_t p = 0; p < product.graph.num_states(); ++p)
    sol->reach_of_[std::size_t(product.game_state[p]) * in.dfa_view.num_states +
                   product.dfa_state[p]] = p;
  const game::GameGraph& g = product.graph;
  RegretReport& rep = sol->report_;
  rep.stats.product_states = g.num_states();

  // Min budget and cooperative cost-to-go by Dijkstra on the product.
  if (opt.progress) opt.progress->phase("min budget");
  ExplicitOptions xo;
  xo.algorithm = ExplicitAlgorithm::dijkstra;
  xo.deadline = opt.deadline;
  rep.min_budget = solve_product(product, Objective::minmax, xo).value[g.initial];
  if (rep.min_budget == kInf) return sol;
  const Value budget = resolve_budget(rep.min_budget, opt.budget);
  if (budget >= Value(1) << 31)
    throw Error(ErrorKind::memory_limit, "regret: budget too large for the fast engine");
  rep.budget = sol->budget_ = budget;
  if (opt.progress) opt.progress->phase("cooperative values");
  const std::vector<Value> coop = solve_product(product, Objective::coop, xo).value;
  rep.coop_value = coop[g.initial];  // ≤ min budget ≤ B

  // alt per choice: the best and second-best c(a) + min_h coop over the state's actions.
  sol->alt_.assign(g.num_choices(), kInf);
  for (std::uint32_t p = 0; p < g.num_states(); ++p) {
    const std::uint32_t c0 = g.choice_begin[p], c1 = g.choice_begin[p + 1];
    if (c1 - c0 < 2) continue;
    Value best = kInf, second = kInf;
    std::uint32_t best_c = c0;
    for (std::uint32_t c = c0; c < c1; ++c) {
      Value m = kInf;
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
        m = std::min(m, coop[g.resp_target[r]]);
      const Value x = add_exact(g.choice_cost[c], m);
      if (x < best) {
        second = best;
        best = x;
        best_c = c;
      } else if (x < second) {
        second = x;
      }
    }
    for (std::uint32_t c = c0; c < c1; ++c) sol->alt_[c] = c == best_c ? second : best;
  }

  if (opt.progress) opt.progress->phase("regret game");
  sol->prepare();
  sol->e_.resize(std::size_t(budget) + 1);
  rep.regret = sol->value_at(g.initial, 0, kInf);
  if (rep.regret == kInf)
    throw Error(ErrorKind::internal,
                "regret game lost although the budget is at least the min budget");

  if (opt.count_graphs) {
    if (opt.progress) opt.progress->phase("graph counts");
    const std::int64_t c_max = max_robot_cost(in.arena, game.graph);
    const UtilityGraph utility_graph = build_graph_of_utility(product, budget, c_max, opt);
    std::vector<Value> best_alternative(utility_graph.choice_prod.size(), kInf);
    std::set<Value> alternative_values;
    for (std::uint32_t x = 0; x < utility_graph.num_states(); ++x)
      for (std::uint32_t c = utility_graph.graph.choice_begin[x];
           c < utility_graph.graph.choice_begin[x + 1]; ++c) {
        best_alternative[c] =
            sol->best_alternative_at(utility_graph.choice_prod[c], utility_graph.util[x]);
        if (best_alternative[c] != kInf) alternative_values.insert(best_alternative[c]);
      }
    rep.graph_of_utility = utility_graph.counts;
    rep.best_alternatives =
        std::vector<Value>(alternative_values.begin(), alternative_values.end());
    rep.graph_of_best_response =
        build_graph_of_best_response(utility_graph, best_alternative, c_max, opt,
                                     utility_graph.num_states())
            .counts;
  }
  std::uint64_t tables = 0;
  for (const auto& t : sol->e_) tables += !t.empty();
  rep.stats.extra["regret_tables"] = tables;
  return sol;
}

}  // namespace quasar::synth
