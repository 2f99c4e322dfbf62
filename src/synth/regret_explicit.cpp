// The explicit reference regret engine (the oracle): REFERENCE-SEMANTICS.md §11 steps 5–11
// literally — min budget by synchronous VI on the full product, G^u by utility-layer BFS,
// cVal by min-min VI on G^u, ba per robot action, G^br by BFS, min-max VI on G^br.
#include <algorithm>
#include <set>

#include "common/error.hpp"
#include "synth/explicit.hpp"
#include "synth/full_product.hpp"
#include "synth/regret_internal.hpp"

namespace quasar::synth {
namespace {

using dd::kInf;
using dd::Value;
using namespace regret_detail;

class ExplicitRegretSolution : public RegretSolution {
 public:
  ExplicitRegretSolution(std::shared_ptr<const game::ExplicitGame> game, game::ProductGame product,
                         std::uint32_t num_dfa)
      : game_(std::move(game)), product_(std::move(product)), index_(*game_, num_dfa) {}

  RegretReport report_;
  std::shared_ptr<const game::ExplicitGame> game_;
  game::ProductGame product_;
  ProductIndex index_;
  UtilityGraph utility_graph_;
  std::vector<Value> best_alternative_;  // per G^u choice
  BestResponseGraph response_graph_;
  LeafValues regret_;  // on G^br

  const RegretReport& report() const override { return report_; }

  Value value(std::span<const std::uint32_t> state, std::uint32_t z, Value u,
              Value b) const override {
    const std::int64_t p = index_.find(state, z);
    if (p < 0) return kInf;
    if (product_.accepting[std::size_t(p)]) return u - std::min(u, b);
    const std::int64_t y = find(std::uint32_t(p), u, b);
    return y < 0 ? kInf : regret_.w[std::size_t(y)];
  }

  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state, std::uint32_t z,
                                         Value u, Value b) const override {
    std::vector<std::uint32_t> ops;
    const std::int64_t p = index_.find(state, z);
    if (p < 0) return ops;
    const std::int64_t y = find(std::uint32_t(p), u, b);
    if (y < 0) return ops;
    const Value w = regret_.w[std::size_t(y)];
    if (w == kInf) return ops;
    const LeafGraph& g = response_graph_.graph;
    const std::uint32_t x = response_graph_.utility_state[std::size_t(y)];
    for (std::uint32_t c = g.choice_begin[std::size_t(y)]; c < g.choice_begin[std::size_t(y) + 1];
         ++c)
      if (regret_.q[c] == w) {
        const std::uint32_t uc =
            utility_graph_.graph.choice_begin[x] + (c - g.choice_begin[std::size_t(y)]);
        ops.push_back(product_.graph.choice_op[utility_graph_.choice_prod[uc]]);
      }
    std::sort(ops.begin(), ops.end());
    return ops;
  }

  Value best_alternative(std::span<const std::uint32_t> state, std::uint32_t z, Value u,
                         std::uint32_t op) const override {
    const std::int64_t p = index_.find(state, z);
    if (p < 0) return kInf;
    const std::int64_t x = utility_graph_.find(std::uint32_t(p), u);
    if (x < 0) return kInf;
    const LeafGraph& g = utility_graph_.graph;
    for (std::uint32_t c = g.choice_begin[std::size_t(x)]; c < g.choice_begin[std::size_t(x) + 1];
         ++c)
      if (product_.graph.choice_op[utility_graph_.choice_prod[c]] == op)
        return best_alternative_[c];
    return kInf;
  }

 private:
  std::int64_t find(std::uint32_t p, Value u, Value b) const {
    const std::int64_t x = utility_graph_.find(p, u);
    if (x < 0) return -1;
    return response_graph_.find(std::uint32_t(x), b);
  }
};

}  // namespace

std::unique_ptr<RegretSolution> solve_regret_explicit(const RegretInput& in,
                                                      const RegretOptions& opt) {
  check_input(in, "the explicit regret engine");
  const game::ExplicitGame& game = *in.game;
  auto sol = std::make_unique<ExplicitRegretSolution>(
      in.game, full_product(game, in.dfa_view, opt.deadline), in.dfa_view.num_states);
  const game::ProductGame& product = sol->product_;
  RegretReport& rep = sol->report_;
  rep.stats.product_states = product.graph.num_states();

  // 1. Min budget: min-max VI on every (s, z) pair (§5.1, §5.4).
  if (opt.progress) opt.progress->phase("min budget");
  {
    ExplicitOptions xo;
    xo.deadline = opt.deadline;
    const ProductValues mm = solve_product(product, Objective::minmax, xo);
    rep.min_budget = mm.value[product.graph.initial];
    rep.iterations.minmax = mm.iterations;
  }
  if (rep.min_budget == kInf) return sol;
  const Value budget = resolve_budget(rep.min_budget, opt.budget);
  check_unrolled_budget(budget, opt.budget, "the reference pipeline (--algorithm vi)",
                        "--algorithm fast");
  rep.budget = budget;
  const std::int64_t c_max = max_robot_cost(in.arena, game.graph);

  // 2. G^u and cVal (§6.1, §6.2; over-budget actions lead to the losing trap: cVal = ∞).
  if (opt.progress) opt.progress->phase("graph of utility");
  sol->utility_graph_ = build_graph_of_utility(product, budget, c_max, opt);
  const UtilityGraph& utility_graph = sol->utility_graph_;
  rep.graph_of_utility = utility_graph.counts;
  const LeafValues coop =
      leaf_value_iteration(utility_graph.graph, false, opt.deadline, "cooperative values");
  rep.iterations.coop = coop.iterations;
  rep.coop_value = coop.w[utility_graph.initial];

  // 3. ba per (G^u state, robot action): min cVal of the other actions (§6.3).
  const LeafGraph& utility_leaves = utility_graph.graph;
  sol->best_alternative_.assign(utility_leaves.resp_begin.size() - 1, kInf);
  std::set<Value> alternative_values;
  for (std::uint32_t x = 0; x < utility_leaves.num_states(); ++x) {
    const std::uint32_t b0 = utility_leaves.choice_begin[x],
                        b1 = utility_leaves.choice_begin[x + 1];
    if (b1 - b0 < 2) continue;  // a single enabled action has no alternative
    for (std::uint32_t c = b0; c < b1; ++c) {
      Value m = kInf;
      for (std::uint32_t c2 = b0; c2 < b1; ++c2)
        if (c2 != c) m = std::min(m, coop.q[c2]);
      sol->best_alternative_[c] = m;
      if (m != kInf) alternative_values.insert(m);
    }
  }
  rep.best_alternatives = std::vector<Value>(alternative_values.begin(), alternative_values.end());

  // 4. G^br and the regret game (§6.4, §6.5).
  if (opt.progress) opt.progress->phase("graph of best response");
  sol->response_graph_ = build_graph_of_best_response(utility_graph, sol->best_alternative_, c_max,
                                                      opt, utility_graph.num_states());
  rep.graph_of_best_response = sol->response_graph_.counts;
  sol->regret_ =
      leaf_value_iteration(sol->response_graph_.graph, true, opt.deadline, "regret game");
  rep.iterations.regret = sol->regret_.iterations;
  rep.regret = sol->regret_.w[sol->response_graph_.initial];
  if (rep.regret == kInf)
    throw Error(ErrorKind::internal,
                "regret game lost although the budget is at least the min budget");
  rep.stats.extra["gu_states_total"] = utility_graph.num_states();
  rep.stats.extra["gbr_states_total"] = sol->response_graph_.utility_state.size();
  return sol;
}

}  // namespace quasar::synth
