#include "synth/symbolic_engine.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/checked.hpp"
#include "common/cpu_time.hpp"
#include "common/error.hpp"
#include "dd/scoped_limits.hpp"
#include "game/symbolic_game.hpp"

namespace quasar::synth {

using dd::Add;
using dd::AddOp;
using dd::Bdd;
using dd::kInf;
using dd::Value;

const char* to_string(SymbolicAlgorithm a) {
  switch (a) {
    case SymbolicAlgorithm::value_iteration:
      return "value_iteration";
    case SymbolicAlgorithm::cost_layered:
      return "cost_layered";
  }
  return "?";
}

namespace {

/// Adds the CPU time of its scope to a counter.
class Tick {
 public:
  explicit Tick(std::uint64_t& acc) : acc_(acc), start_(process_cpu_us()) {}
  ~Tick() { acc_ += process_cpu_us() - start_; }
  Tick(const Tick&) = delete;
  Tick& operator=(const Tick&) = delete;

 private:
  std::uint64_t& acc_;
  std::uint64_t start_;
};

/// The symbolic operators of one solve: the game's relations (either form) plus the
/// objective's human quantifier. "Groups" are the robot write sets of the framed form (one
/// group, the full t, in the full form): the human step and the per-layer sets over
/// (x, t_W, z) are computed once per group.
class Ops {
 public:
  /// CPU microseconds per kind of step (engine statistics: where a solve spends its time).
  struct Timers {
    std::uint64_t response = 0, robot = 0, normalize = 0, compose = 0;
  };
  mutable Timers timers;

  Ops(const game::SymbolicGame& g, Objective obj, const Bdd& domain)
      : g_(g),
        m_(g.manager()),
        adversarial_(obj != Objective::coop),
        framed_(g.form() == game::RelationForm::framed),
        domain_(domain) {
    target_ = domain & g.accepting();
    inf_ = m_.add_inf();
    zero_ = m_.add_const(0);
    // Cutting the relations down to the expandable states (domain, not accepting) and their
    // robot successors was measured slower on the IROS instances: the unrestricted ones are
    // smaller diagrams. Values outside the domain are discarded by normalize() anyway.
    if (framed_) {
      for (const auto& r : g.framed_relations()) rels_.push_back({r.rel, r.group, r.cost});
    } else {
      for (const auto& r : g.robot_relations()) rels_.push_back({r.rel, 0, r.cost});
    }
  }

  const Bdd& target() const { return target_; }
  const Bdd& domain() const { return domain_; }
  std::size_t num_relations() const { return rels_.size(); }
  std::int64_t cost(std::size_t i) const { return rels_[i].cost; }
  std::int64_t max_cost() const {
    std::int64_t c = 1;
    for (const auto& r : rels_) c = std::max(c, r.cost);
    return c;
  }
  std::size_t num_groups() const { return framed_ ? g_.framed_groups().size() : 1; }
  std::uint32_t group_of_op(std::uint32_t op) const { return framed_ ? g_.group_of(op) : 0; }

  /// Per group: V(x, t, z) from W(x, z), the value after the robot reached t from x, over
  /// the human's responses {t} ∪ {y : H(x, t, y)}, each successor read through the DFA step.
  std::vector<Add> response_values(const Add& w) const {
    const Tick tick(timers.response);
    Add u;
    {
      const Tick t2(timers.compose);
      // (Simplifying w against the domain first — Manager::simplify — was measured: faster
      // on varying_locs/p09, slower on the kitchen world and varying_boxes; not used.)
      u = m_.vector_compose(w, g_.dfa_step());
    }
    std::vector<Add> out;
    if (!framed_) {
      const Add ut = m_.permute(u, g_.swap_xt());
      const Add uy = m_.permute(u, g_.swap_xy());
      out.push_back(combine(ut, human_value(g_.human(), uy, g_.y_set())));
      return out;
    }
    for (const auto& grp : g_.framed_groups()) {
      Add v = m_.permute(u, grp.x_to_t);
      for (const auto& h : grp.human)
        v = combine(v, human_value(h.rel, m_.permute(u, h.x_to_succ), h.y_bits));
      out.push_back(v);
    }
    return out;
  }

  /// c_i + min_t [R_i(x, t)] V(x, t, z) of relation i.
  Add robot_value(std::size_t i, const std::vector<Add>& v) const {
    const Rel& r = rels_[i];
    const Add q = m_.and_abstract(AddOp::min, r.rel, v[r.group], t_bits(r.group));
    return plus_saturating(q, r.cost);
  }

  /// min over all relations.
  Add robot_value(const std::vector<Add>& v) const {
    const Tick tick(timers.robot);
    Add best = inf_;
    for (std::size_t i = 0; i < rels_.size(); ++i) best = dd::min(best, robot_value(i, v));
    return best;
  }

  /// q + c, saturating finite sums at kOverflowCost as the explicit engines do (a choice
  /// that overflows is worse than any other; the caller reports an overflow only if the
  /// initial value saturates). The clamp is built only when the plain sum overflows.
  Add plus_saturating(const Add& q, Value c) const {
    try {
      return m_.apply(AddOp::plus, q, m_.add_const(c));
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::input) throw;
    }
    const Add capped = dd::min(q, m_.add_const(kOverflowCost - c));
    return m_.ite(m_.finite(q), m_.apply(AddOp::plus, capped, m_.add_const(c)), inf_);
  }

  /// Restricts to the domain and pins the target at 0.
  Add normalize(const Add& w) const {
    const Tick tick(timers.normalize);
    return m_.ite(target_, zero_, m_.ite(domain_, w, inf_));
  }

  /// Per group: (x, t, z) such that every successor of (x, t) is in S (coop: some successor).
  std::vector<Bdd> good(const Bdd& s) const {
    const Tick tick(timers.response);
    Bdd su;
    {
      const Tick t2(timers.compose);
      su = m_.vector_compose(s, g_.dfa_step());
    }
    std::vector<Bdd> out;
    if (!framed_) {
      const Bdd st = m_.permute(su, g_.swap_xt());
      const Bdd sy = m_.permute(su, g_.swap_xy());
      out.push_back(human_good(st, g_.human(), sy, g_.y_set()));
      return out;
    }
    for (const auto& grp : g_.framed_groups()) {
      Bdd gd = m_.permute(su, grp.x_to_t);
      for (const auto& h : grp.human) {
        if (adversarial_ && gd.is_false()) break;
        gd = human_good(gd, h.rel, m_.permute(su, h.x_to_succ), h.y_bits);
      }
      out.push_back(gd);
    }
    return out;
  }

  /// Controllable predecessors through relation i of the sets good(S).
  /// (Not timed here: a timer per relation costs a system call each; callers time the loop.)
  Bdd cpre(std::size_t i, const std::vector<Bdd>& good_s) const {
    const Rel& r = rels_[i];
    return m_.and_exists(r.rel, good_s[r.group], t_bits(r.group));
  }

 private:
  struct Rel {
    Bdd rel;
    std::uint32_t group;
    std::int64_t cost;
  };

  const dd::VarSet& t_bits(std::uint32_t group) const {
    return framed_ ? g_.framed_groups()[group].t_bits : g_.t_set();
  }
  /// The pass value combined with one human part's value.
  Add combine(const Add& a, const Add& b) const {
    return adversarial_ ? dd::max(a, b) : dd::min(a, b);
  }
  Add human_value(const Bdd& h, const Add& u_succ, const dd::VarSet& ys) const {
    // Values are ≥ 0, so 0 is neutral for the max where no human move exists (inf for min).
    if (adversarial_) return m_.and_abstract(AddOp::max, h, u_succ, ys);
    return m_.and_abstract(AddOp::min, h, u_succ, ys);
  }
  /// acc (pass, or earlier parts) combined with one human part: all / some responses in S.
  Bdd human_good(const Bdd& acc, const Bdd& h, const Bdd& s_succ, const dd::VarSet& ys) const {
    if (adversarial_) return acc & !m_.and_exists(h, !s_succ, ys);
    return acc | m_.and_exists(h, s_succ, ys);
  }

  const game::SymbolicGame& g_;
  dd::Manager& m_;
  bool adversarial_;
  bool framed_;
  std::vector<Rel> rels_;
  Bdd domain_;
  Bdd target_;
  Add inf_, zero_;
};

/// What an algorithm hands to the solution.
struct Solved {
  Add w;               ///< values (qualitative: attractor ranks), inf outside the domain
  std::vector<Add> v;  ///< V*(x, t, z) per group, for strategy recovery (empty: on demand)
  std::uint32_t iterations = 0;
  std::uint64_t layers_computed = 0;  ///< cost_layered: the candidate values computed
};

class SymbolicSolution final : public Solution {
 public:
  SymbolicSolution(std::unique_ptr<game::SymbolicGame> g, Objective obj, Bdd domain, Solved solved,
                   EngineStats stats)
      : g_(std::move(g)),
        obj_(obj),
        domain_(std::move(domain)),
        w_(std::move(solved.w)),
        v_(std::move(solved.v)),
        iterations_(solved.iterations),
        stats_(std::move(stats)) {
    std::vector<std::uint32_t> s0(g_->arena().task.initial.begin(), g_->arena().task.initial.end());
    if (g_->arena().human_bound) s0.push_back(*g_->arena().human_bound);
    initial_ = value(s0, g_->dfa().initial());
  }

  Objective objective() const override { return obj_; }
  dd::Value initial_value() const override { return initial_; }
  std::uint32_t iterations() const override { return iterations_; }

  dd::Value value(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const override {
    const Value v = raw(state, dfa_state);
    if (obj_ == Objective::qual) return v == kInf ? kInf : 0;
    return v;
  }

  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                         std::uint32_t dfa_state) const override {
    std::vector<std::uint32_t> out;
    if (g_->dfa().accepting(dfa_state)) return out;
    const Value w = raw(state, dfa_state);
    if (w == kInf) return out;
    if (v_.empty()) {
      // V* is needed only for strategies: built on the first query, not by every solve.
      // Ranks (qualitative) are min-max values with unit costs: the max over responses.
      const Objective o = obj_ == Objective::qual ? Objective::minmax : obj_;
      v_ = Ops(*g_, o, domain_).response_values(w_);
    }
    std::vector<std::uint32_t> ops = g_->arena().robot_ops;
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    for (std::uint32_t a : ops) {
      const auto t = g_->robot_successor(state, a);
      if (!t) continue;
      const std::uint32_t group = g_->form() == game::RelationForm::framed ? g_->group_of(a) : 0;
      const Value after =
          g_->manager().eval(v_.at(group), g_->assignment(state, dfa_state, *t).span());
      if (after == kInf) continue;
      const Value c = obj_ == Objective::qual ? 1 : g_->arena().task.operators[a].cost;
      if (after + c == w) out.push_back(a);
    }
    return out;
  }

  EngineStats engine_stats() const override { return stats_; }

 private:
  Value raw(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const {
    return g_->manager().eval(w_, g_->assignment(state, dfa_state).span());
  }

  std::unique_ptr<game::SymbolicGame> g_;
  Objective obj_;
  Bdd domain_;
  Add w_;  ///< values (qualitative: attractor ranks), inf outside the reachable product
  mutable std::vector<Add> v_;  ///< V*(x, t, z) per relation group, from w_, for strategies
  std::uint32_t iterations_;
  EngineStats stats_;
  Value initial_ = kInf;
};

bool initial_in(const game::SymbolicGame& g, const Bdd& s) {
  return (g.initial() & !s).is_false();
}

/// §2.6: Win_0 = target; stop as soon as the initial state is winning, or at the fixpoint.
Solved solve_attractor(const game::SymbolicGame& g, const Ops& ops, const SymbolicOptions& o) {
  dd::Manager& m = g.manager();
  Solved out;
  Bdd win = ops.target();
  out.w = m.ite(win, m.add_const(0), m.add_inf());
  std::uint32_t j = 0;
  // Win_{-1} = ∅: with no reachable target the fixpoint is found at j = 0.
  while (!win.is_false()) {
    o.deadline.check("symbolic attractor");
    if (initial_in(g, win)) break;
    const std::vector<Bdd> good = ops.good(win);
    Bdd next = win;
    {
      const Tick tick(ops.timers.robot);
      for (std::size_t i = 0; i < ops.num_relations(); ++i) next |= ops.cpre(i, good);
    }
    next &= ops.domain();
    ++j;
    if (o.progress) o.progress->step(j, 0);
    if (next == win) break;
    out.w = m.ite(next & !win, m.add_const(Value(j)), out.w);
    win = next;
  }
  out.iterations = j;
  return out;
}

/// §5.1 value iteration: W_{k+1} = min(W_k, min_a (c(a) + max_h W_k(succ))).
Solved solve_value_iteration(const game::SymbolicGame& g, const Ops& ops,
                             const SymbolicOptions& o) {
  dd::Manager& m = g.manager();
  Solved out;
  Add prev = m.add_inf();
  Add cur = ops.normalize(m.ite(ops.target(), m.add_const(0), m.add_inf()));
  std::uint32_t k = 0;
  while (cur != prev) {
    o.deadline.check("symbolic value iteration");
    prev = cur;
    out.v = ops.response_values(prev);
    cur = ops.normalize(dd::min(prev, ops.robot_value(out.v)));
    ++k;
    if (o.progress) o.progress->step(k, 0);
  }
  out.iterations = k;
  out.w = cur;
  return out;
}

/// Cost-layered attractor: L_v = {W* ≤ v} = Acc ∪ ⋃_r CPre_r(L_{v - c_r}), to the fixpoint.
/// L_v changes only at values p + c_r where p is a value at which it changed, so only those
/// candidate values are computed (in increasing order): the work grows with the number of
/// distinct values, not with their size (a weight of 10^7 used to mean 10^7 layers).
Solved solve_cost_layered(const game::SymbolicGame& g, const Ops& ops, const SymbolicOptions& o) {
  dd::Manager& m = g.manager();
  Solved out;
  const std::int64_t cmax = ops.max_cost();
  std::set<std::int64_t> costs;
  for (std::size_t i = 0; i < ops.num_relations(); ++i) costs.insert(ops.cost(i));
  // good(L_p) at every change point p still needed: L_v = L_p for p ≤ v < the next one.
  std::map<std::int64_t, std::vector<Bdd>> goods;
  std::set<std::int64_t> todo;
  Bdd last = ops.target();
  out.w = m.ite(last, m.add_const(0), m.add_inf());
  auto changed_at = [&](std::int64_t p, const Bdd& layer) {
    goods[p] = ops.good(layer);
    for (std::int64_t c : costs) {
      if (p > (dd::kInf - 1) - c)
        throw Error(ErrorKind::usage, "symbolic cost-layered attractor: values beyond " +
                                          std::to_string(dd::kInf - 1));
      todo.insert(p + c);
    }
    // Entries followed by another one at or below p - cmax are never read again.
    while (goods.size() > 1 && std::next(goods.begin())->first <= p - cmax)
      goods.erase(goods.begin());
  };
  changed_at(0, last);
  std::int64_t v = 0;
  while (!todo.empty()) {
    o.deadline.check("symbolic cost-layered attractor");
    v = *todo.begin();
    todo.erase(todo.begin());
    ++out.layers_computed;
    Bdd next = last;
    {
      const Tick tick(ops.timers.robot);
      for (std::size_t i = 0; i < ops.num_relations(); ++i) {
        const std::int64_t back = v - ops.cost(i);  // L_{v - c}
        if (back < 0) continue;
        auto it = goods.upper_bound(back);
        next |= ops.cpre(i, std::prev(it)->second);
      }
    }
    next = (next | ops.target()) & ops.domain();
    if (o.progress) o.progress->step(std::uint64_t(v), 0);
    if (next == last) continue;
    out.w = m.ite(next & !last, m.add_const(Value(v)), out.w);
    last = next;
    changed_at(v, last);
  }
  // The last value computed: the last change plus c_max, as when every layer was computed.
  if (v > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
    throw Error(ErrorKind::usage, "symbolic cost-layered attractor: " + std::to_string(v) +
                                      " layers do not fit the iteration counter");
  out.iterations = std::uint32_t(v);
  return out;
}

/// The engine's counters after a solve (the manager's, the game's and the value's).
EngineStats collect_stats(dd::Manager& m, const game::SymbolicGame& g, const Ops& ops,
                          const Bdd& domain, const Solved& solved,
                          std::chrono::steady_clock::duration build,
                          std::chrono::steady_clock::duration solve) {
  using std::chrono::microseconds;
  const dd::Stats ks = m.stats();
  EngineStats stats;
  stats.bool_vars = g.num_state_bits() + g.num_dfa_bits();
  stats.bool_vars_total = m.num_vars();
  stats.state_bits = g.num_state_bits();
  stats.dfa_bits = g.num_dfa_bits();
  stats.relations = ops.num_relations();
  stats.extra["relation_groups"] = ops.num_groups();
  stats.relation_nodes = g.relation_nodes();
  stats.reachable_states = std::uint64_t(g.num_game_states());
  stats.product_states = std::uint64_t(g.num_product_states());
  stats.domain_states = std::uint64_t(g.count_product_states(domain));
  stats.reach_layers = g.reach_layers();
  stats.extra["relations_us"] = g.relations_us();
  stats.extra["reach_us"] = g.reach_us();
  for (const auto& [phase, us] : g.phase_cpu_us()) stats.extra["cpu_" + phase + "_us"] = us;
  stats.value_nodes = m.node_count(solved.w);
  stats.peak_nodes = ks.peak_live_nodes;
  stats.nodes_created = ks.nodes_created;
  stats.gc_count = ks.gc_count;
  stats.build_us = std::uint64_t(std::chrono::duration_cast<microseconds>(build).count());
  stats.solve_us = std::uint64_t(std::chrono::duration_cast<microseconds>(solve).count());
  return stats;
}

}  // namespace

std::unique_ptr<Solution> solve_symbolic(const game::Arena& arena, const ltlf::Dfa& dfa,
                                         std::span<const game::Proposition> props,
                                         const SymbolicOptions& options) {
  if (options.objective == Objective::regret)
    throw Error(ErrorKind::usage, "synth: regret games are solved by synth/regret.hpp");
  if (settings::is_admissible(options.objective))
    throw Error(ErrorKind::usage,
                "synth: admissible objectives are solved by synth/admissible.hpp");
  using Clock = std::chrono::steady_clock;
  dd::Manager& m = dfa.manager();
  const dd::ScopedLimits guard(m, options.node_limit, options.deadline);
  const auto t0 = Clock::now();
  if (options.progress) options.progress->phase("symbolic game");
  game::SymbolicGameOptions go;
  go.tr = options.tr;
  go.form = options.relations;
  go.human_parts = options.human_parts;
  go.order = options.order;
  go.human_restrict = options.human_restrict;
  auto g = std::make_unique<game::SymbolicGame>(arena, dfa, props, go, options.deadline);
  const auto t1 = Clock::now();
  const std::uint64_t c1 = process_cpu_us();

  const Bdd domain = options.domain == ProductDomain::reachable
                         ? g->reachable()
                         : g->reference_domain(options.deadline);
  const std::uint64_t domain_cpu = process_cpu_us() - c1;
  const Ops ops(*g, options.objective, domain);
  const bool attractor = options.objective == Objective::qual;
  if (options.progress) options.progress->phase(attractor ? "attractor" : "value iteration");
  Solved solved = attractor ? solve_attractor(*g, ops, options)
                  : options.algorithm == SymbolicAlgorithm::value_iteration
                      ? solve_value_iteration(*g, ops, options)
                      : solve_cost_layered(*g, ops, options);
  const auto t2 = Clock::now();
  const std::uint64_t solve_cpu = process_cpu_us() - c1;

  EngineStats stats = collect_stats(m, *g, ops, domain, solved, t1 - t0, t2 - t1);
  stats.extra["cpu_solve_us"] = solve_cpu;
  if (!attractor && options.algorithm == SymbolicAlgorithm::cost_layered)
    stats.extra["layers_computed"] = solved.layers_computed;
  stats.extra["cpu_solve_domain_us"] = domain_cpu;
  stats.extra["cpu_solve_response_us"] = ops.timers.response;
  stats.extra["cpu_solve_compose_us"] = ops.timers.compose;
  stats.extra["cpu_solve_robot_us"] = ops.timers.robot;
  stats.extra["cpu_solve_normalize_us"] = ops.timers.normalize;
  return std::make_unique<SymbolicSolution>(std::move(g), options.objective, domain,
                                            std::move(solved), std::move(stats));
}

}  // namespace quasar::synth
