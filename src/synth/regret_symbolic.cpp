// The paper's symbolic regret variant (REFERENCE-SEMANTICS.md §6, the "fully symbolic"
// column of §6.6), on game::SymbolicGame:
//
//  1. min budget: symbolic min-max value iteration (synth::solve_symbolic, reference domain,
//     so its iteration count is the reference's) → B (§5.4);
//  2. utility variables u ∈ 0..B (current / next copies, interleaved) and one utility
//     relation per distinct cost, U_c(u, un) ⇔ un = u + c ≤ B; G^u = forward layers from
//     (s0, z0, 0) through (robot relation × human relation × DFA relation × U_c), accepting
//     states not expanded;
//  3. cVal: ADD min-min on G^u — leaves worth their utility, edges 0, the successor value
//     read at u + c through U_c, every result restricted to the reachable G^u;
//  4. ba: the explicit loop of §6.3 over the expanded G^u states and their enabled robot
//     actions, cVal looked up in the ADD (an action without a within-budget successor has
//     cVal = ∞, §9.2; one enabled action, or no finite alternative → ∞);
//  5. best-alternative variables b ∈ ba_set ∪ {∞} (encoded as the index into the ascending
//     list, ∞ last, so min on values = min on indices) and the G^br relation per robot
//     relation, T_r(x, t, z, u, b, bn) = R_r(x, t) ∧ bn = min(b, ba_a(x, z, u)); G^br =
//     forward layers from (s0, z0, 0, ∞);
//  6. ADD min-max on G^br: leaves worth u − min(u, b), edges 0, over-budget = losing.
//
// Iteration counts follow the oracle's conventions (regret.hpp); with
// RegretOptions::utility_zero_code the cooperative layer reproduces the reference's §9.4
// artefact instead. Counts are sat-counts of the reachable sets; edges are, per expanded
// state, 1 + (number of human successors) per within-budget action and one trap edge per
// over-budget action (the reference's §8.2 numbers), summed from ADDs over x (exact when
// distinct human moves lead to distinct states, as in every PDDL game here).
#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/bits.hpp"
#include "common/error.hpp"
#include "dd/scoped_limits.hpp"
#include "game/symbolic_game.hpp"
#include "ltlf/dfa.hpp"
#include "synth/regret.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::synth {

namespace {

using dd::Add;
using dd::AddOp;
using dd::Bdd;
using dd::kInf;
using dd::Value;
using dd::Var;

/// A bounded counter (u or b) as two interleaved bit vectors: current and next.
struct Counter {
  std::vector<Var> cur, nxt;
  dd::VarSet cur_set, nxt_set;
  dd::Permutation swap;

  void create(dd::Manager& m, std::uint32_t nbits) {
    for (std::uint32_t i = 0; i < nbits; ++i) {
      cur.push_back(m.new_var());
      nxt.push_back(m.new_var());
    }
    cur_set = m.var_set(cur);
    nxt_set = m.var_set(nxt);
    std::vector<std::pair<Var, Var>> p;
    for (std::uint32_t i = 0; i < nbits; ++i) {
      p.emplace_back(cur[i], nxt[i]);
      p.emplace_back(nxt[i], cur[i]);
    }
    swap = m.permutation(p);
  }
  static Bdd code(dd::Manager& m, const std::vector<Var>& bits, std::uint64_t k) {
    const std::size_t n = bits.size();
    Bdd r = m.bdd_true();
    for (std::size_t i = 0; i < n; ++i)
      r &= ((k >> (n - 1 - i)) & 1u) ? m.var(bits[i]) : m.nvar(bits[i]);
    return r;
  }
  /// ADD over `cur` whose value is the encoded number.
  Add number(dd::Manager& m) const {
    Add r = m.add_const(0);
    const std::size_t n = cur.size();
    for (std::size_t i = 0; i < n; ++i)
      r = r + m.add_from_bdd(m.var(cur[i]), Value{1} << (n - 1 - i), 0);
    return r;
  }
  void put(game::Assignment& a, const std::vector<Var>& bits, std::uint64_t k) const {
    const std::size_t n = bits.size();
    for (std::size_t i = 0; i < n; ++i) a[bits[i]] = ((k >> (n - 1 - i)) & 1u) != 0;
  }
};

/// The regret game's symbolic pieces shared by the phases and the solution.
struct Encoding {
  std::unique_ptr<game::SymbolicGame> g;
  dd::Manager* m = nullptr;
  Value budget = 0;
  Counter u, b;
  std::vector<Var> x_and_t;  ///< x ∪ t
  dd::VarSet x_and_t_set, tbn_set;
  std::map<std::int64_t, Bdd> util;       ///< U_c(u, un) per distinct cost
  std::map<std::int64_t, Bdd> util_coop;  ///< U_c as the cooperative layer reads it (§9.4)
  Bdd valid_u;                            ///< u ≤ B
  Add u_number;
  std::int64_t c_max = 1;
};

/// Successor values through the utility relation: f(x, z, u, …) at u + c (∞ if over B).
Add shift(const Encoding& e, const Add& f, const Bdd& uc) {
  dd::Manager& m = *e.m;
  return m.and_abstract(AddOp::min, uc, m.permute(f, e.u.swap), e.u.nxt_set);
}

/// V(x, t, z, …) from S(x, z, …) (the successor's value with the DFA step already read):
/// over the human's responses {t} ∪ {y : H(x, t, y)}, max (adversarial) or min.
Add responses(const Encoding& e, const Add& s, bool adversarial) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  const Add st = m.permute(s, g.swap_xt());
  const Add sy = m.permute(s, g.swap_xy());
  if (adversarial) {
    // Values are ≥ 0: 0 is neutral where the human has no move.
    return dd::max(st, m.and_abstract(AddOp::max, g.human(), sy, g.y_set()));
  }
  return dd::min(st, m.and_abstract(AddOp::min, g.human(), sy, g.y_set()));
}

/// Forward image of the expandable set `exp` (over x, z, u[, b]). `rels` are the robot
/// relations (over x, t[, z, u, b, bn]); with_b: they carry b → bn.
Bdd image(const Encoding& e, const Bdd& exp, const std::vector<std::pair<Bdd, std::int64_t>>& rels,
          bool with_b) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  std::map<std::int64_t, Bdd> by_cost;
  for (const auto& [rel, cost] : rels) {
    const Bdd s = with_b ? m.and_exists(exp, rel, e.b.cur_set) : exp & rel;
    if (s.is_false()) continue;
    Bdd succ = m.permute(m.exists(s, g.x_set()), g.swap_xt());
    succ |= m.permute(m.and_exists(s, g.human(), e.x_and_t_set), g.swap_xy());
    auto [it, fresh] = by_cost.emplace(cost, succ);
    if (!fresh) it->second |= succ;
  }
  Bdd next = m.bdd_false();
  for (const auto& [cost, succ] : by_cost) {
    Bdd shifted = m.permute(m.and_exists(succ, e.util.at(cost), e.u.cur_set), e.u.swap);
    if (with_b) shifted = m.permute(shifted, e.b.swap);
    next |= shifted;
  }
  return m.permute(m.and_exists(next, g.dfa_relation(), g.z_set()), g.swap_zzn());
}

struct Layered {
  Bdd reach, expanded, leaves;
};

Layered forward(const Encoding& e, const Bdd& init,
                const std::vector<std::pair<Bdd, std::int64_t>>& rels, bool with_b,
                const RegretOptions& o, const char* what) {
  Layered r;
  const Bdd not_acc = !e.g->accepting();
  r.reach = init;
  Bdd frontier = init;
  std::uint64_t layer = 0;
  while (!frontier.is_false()) {
    o.deadline.check(what);
    if (o.progress) o.progress->step(++layer, 0);
    const Bdd next = image(e, frontier & not_acc, rels, with_b);
    frontier = next & !r.reach;
    r.reach |= frontier;
  }
  r.expanded = r.reach & not_acc;
  r.leaves = r.reach & e.g->accepting();
  return r;
}

/// Per distinct cost, over x: Σ_a Σ_t R_a(x, t) · (1 + |{y : H(x, t, y)}|) (the responses
/// of the enabled actions of that cost) and the number of enabled actions of that cost.
struct Degrees {
  std::map<std::int64_t, Add> responses, actions;
};

Degrees degrees(const Encoding& e, std::span<const std::uint32_t> robot_ops) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  const Add per_t =
      m.add_const(1) + m.abstract(AddOp::plus, m.add_from_bdd(g.human(), 1, 0), g.y_set());
  Degrees d;
  for (std::uint32_t a : robot_ops) {
    const std::int64_t c = g.arena().cost(a);
    const Bdd& r = g.operator_relation(a);
    const Add resp = m.abstract(AddOp::plus, m.ite(r, per_t, m.add_const(0)), g.t_set());
    const Add act = m.add_from_bdd(m.exists(r, g.t_set()), 1, 0);
    auto [it, fresh] = d.responses.emplace(c, resp);
    if (!fresh) it->second = it->second + resp;
    auto [jt, jfresh] = d.actions.emplace(c, act);
    if (!jfresh) jt->second = jt->second + act;
  }
  return d;
}

/// The distinct finite leaf values of f restricted to `where`, ascending.
std::vector<Value> finite_values(dd::Manager& m, const Bdd& where, const Add& f) {
  std::vector<Value> v = m.leaves(m.ite(where, f, m.add_inf()));
  if (!v.empty() && v.back() == kInf) v.pop_back();
  return v;
}

/// Counts as the reference reports them (regret.hpp): states, leaves, edges incl. trap
/// edges, leaf values, fp_layer.
RegretGraphCounts counts(const Encoding& e, const Layered& l, const Degrees& deg,
                         const Add& leaf_value, const std::vector<Var>& extra) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  std::vector<Var> all = g.x_vars();
  all.insert(all.end(), g.z_vars().begin(), g.z_vars().end());
  all.insert(all.end(), e.u.cur.begin(), e.u.cur.end());
  all.insert(all.end(), extra.begin(), extra.end());
  RegretGraphCounts c;
  c.states = std::uint64_t(m.sat_count(l.expanded, all.size()));
  c.leaves = std::uint64_t(m.sat_count(l.leaves, all.size()));
  // Within budget one edge per human response; over budget one edge to the trap per action
  // (the reference's counts, §8.2).
  const dd::VarSet all_set = m.var_set(all);
  Value edges = 0;
  for (const auto& [cost, d] : deg.responses) {
    const Bdd within = m.exists(e.util.at(cost), e.u.nxt_set);
    edges +=
        m.abstract(AddOp::plus, m.ite(l.expanded & within, d, m.add_const(0)), all_set).value();
    edges +=
        m.abstract(AddOp::plus,
                   m.ite(l.expanded & e.valid_u & !within, deg.actions.at(cost), m.add_const(0)),
                   all_set)
            .value();
  }
  c.edges = std::uint64_t(edges);
  c.leaf_values = finite_values(m, l.leaves, leaf_value);
  // fp_layer: the largest utility generated (the trap's B if some action exceeds B) + c_max.
  const std::vector<Value> us = finite_values(m, l.reach, e.u_number);
  Value top = us.empty() ? 0 : us.back();
  for (const auto& r : g.robot_relations()) {
    const Bdd over = e.valid_u & !m.exists(e.util.at(r.cost), e.u.nxt_set);
    if (!m.and_exists(l.expanded & over, r.rel, g.t_set()).is_false()) top = e.budget;
  }
  c.fp_layer = std::uint32_t(top + e.c_max);
  return c;
}

/// Synchronous value iteration W_{k+1} = norm(min(W_k, step(W_k))) from W_0 = norm(∞),
/// stopping at the first k with W_k = W_{k-1} (§5.1). Returns W* and k.
template <class Step, class Norm>
std::pair<Add, std::uint32_t> iterate(dd::Manager& m, const Step& step, const Norm& norm,
                                      const RegretOptions& o, const char* what) {
  Add prev = m.add_inf();
  Add cur = norm(prev);
  std::uint32_t k = 0;
  while (cur != prev) {
    o.deadline.check(what);
    prev = cur;
    cur = norm(dd::min(prev, step(prev)));
    ++k;
    if (o.progress) o.progress->step(k, 0);
  }
  return {cur, k};
}

class SymbolicRegretSolution final : public RegretSolution {
 public:
  SymbolicRegretSolution(RegretReport report, Encoding enc, Add w, std::map<std::int64_t, Add> v,
                         std::map<std::uint32_t, Add> alternative,
                         std::vector<Value> alternative_values)
      : report_(std::move(report)),
        e_(std::move(enc)),
        w_(std::move(w)),
        v_(std::move(v)),
        best_alternative_(std::move(alternative)),
        alternative_values_(std::move(alternative_values)) {
    robot_ops_ = e_.g->arena().robot_ops;
    std::sort(robot_ops_.begin(), robot_ops_.end());
    robot_ops_.erase(std::unique(robot_ops_.begin(), robot_ops_.end()), robot_ops_.end());
  }
  /// No winning strategy: only the report.
  explicit SymbolicRegretSolution(RegretReport report) : report_(std::move(report)) {}

  const RegretReport& report() const override { return report_; }

  Value value(std::span<const std::uint32_t> state, std::uint32_t dfa_state, Value u,
              Value b) const override {
    if (!e_.g || u < 0 || u > e_.budget) return kInf;
    if (dfa_state < e_.g->dfa().num_states() && e_.g->dfa().accepting(dfa_state))
      return u - std::min(u, b);
    const auto bi = b_index(b);
    if (!bi) return kInf;
    game::Assignment a = e_.g->assignment(state, dfa_state);
    e_.u.put(a, e_.u.cur, std::uint64_t(u));
    e_.b.put(a, e_.b.cur, *bi);
    return e_.m->eval(w_, a.span());
  }

  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                         std::uint32_t dfa_state, Value u, Value b) const override {
    std::vector<std::uint32_t> out;
    const Value w = value(state, dfa_state, u, b);
    if (w == kInf || e_.g->dfa().accepting(dfa_state)) return out;
    for (std::uint32_t op : robot_ops_) {
      const std::int64_t c = e_.g->arena().cost(op);
      if (u + c > e_.budget) continue;
      const auto t = e_.g->robot_successor(state, op);
      if (!t) continue;
      const auto bi = b_index(std::min(b, best_alternative(state, dfa_state, u, op)));
      if (!bi) continue;
      game::Assignment a = e_.g->assignment(state, dfa_state, *t);
      e_.u.put(a, e_.u.cur, std::uint64_t(u));
      e_.b.put(a, e_.b.nxt, *bi);
      if (e_.m->eval(v_.at(c), a.span()) == w) out.push_back(op);
    }
    return out;
  }

  Value best_alternative(std::span<const std::uint32_t> state, std::uint32_t dfa_state, Value u,
                         std::uint32_t op) const override {
    if (!e_.g || u < 0 || u > e_.budget) return kInf;
    const auto it = best_alternative_.find(op);
    if (it == best_alternative_.end()) return kInf;
    game::Assignment a = e_.g->assignment(state, dfa_state);
    e_.u.put(a, e_.u.cur, std::uint64_t(u));
    return e_.m->eval(it->second, a.span());
  }

 private:
  std::optional<std::uint64_t> b_index(Value b) const {
    const auto it = std::lower_bound(alternative_values_.begin(), alternative_values_.end(), b);
    if (it == alternative_values_.end() || *it != b) return std::nullopt;
    return std::uint64_t(it - alternative_values_.begin());
  }

  RegretReport report_;
  Encoding e_;
  Add w_;                          ///< W* of the regret game over (x, z, u, b)
  std::map<std::int64_t, Add> v_;  ///< per cost: max over responses of W* at (x, t, z, u, bn)
  std::map<std::uint32_t, Add>
      best_alternative_;                   ///< per robot operator: ba over (x, z, u), ∞ elsewhere
  std::vector<Value> alternative_values_;  ///< ba_set ascending, kInf last
  std::vector<std::uint32_t> robot_ops_;
};

}  // namespace

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t us_between(Clock::time_point from, Clock::time_point to) {
  return std::uint64_t(std::chrono::duration_cast<std::chrono::microseconds>(to - from).count());
}

/// Phase 1: the min budget (the symbolic min-max game on the reference domain, §5.1).
void solve_min_budget(const RegretInput& input, const RegretOptions& options,
                      RegretReport& report) {
  SymbolicOptions symbolic_options;
  symbolic_options.objective = Objective::minmax;
  symbolic_options.tr = options.tr;
  symbolic_options.domain = ProductDomain::full;
  symbolic_options.deadline = options.deadline;
  symbolic_options.node_limit = options.node_limit;
  symbolic_options.progress = options.progress;
  if (options.progress) options.progress->phase("min budget");
  const auto minmax =
      solve_symbolic(input.arena, input.dfa, input.dfa_view.props, symbolic_options);
  report.min_budget = minmax->initial_value();
  report.iterations.minmax = minmax->iterations();
}

/// The symbolic game and the utility counter with its relations U_c (and the cooperative
/// layer's U_c, §9.4).
Encoding make_encoding(const RegretInput& input, const RegretOptions& options, Value budget) {
  dd::Manager& m = input.dfa.manager();
  Encoding e;
  e.m = &m;
  e.budget = budget;
  if (options.progress) options.progress->phase("symbolic game");
  e.g = std::make_unique<game::SymbolicGame>(input.arena, input.dfa, input.dfa_view.props,
                                             options.tr, options.deadline);
  const game::SymbolicGame& g = *e.g;
  // Utility bits below the game bits: measured 2.5x faster than on top (ARIA LAB).
  e.u.create(m, bits_for(std::uint64_t(budget) + 1));
  e.x_and_t = g.x_vars();
  e.x_and_t.insert(e.x_and_t.end(), g.t_vars().begin(), g.t_vars().end());
  e.x_and_t_set = m.var_set(e.x_and_t);
  e.u_number = e.u.number(m);
  e.valid_u = m.bdd_false();
  for (Value k = 0; k <= budget; ++k) e.valid_u |= Counter::code(m, e.u.cur, std::uint64_t(k));
  // §9.4: with B + 1 = 2^k the reference's all-zero utility code is B, and an over-budget
  // action "reaches" utility B at its real successor — only in the cooperative layer.
  const bool zero_code =
      options.utility_zero_code && ((std::uint64_t(budget) + 1) & std::uint64_t(budget)) == 0;
  for (const auto& r : g.robot_relations()) {
    e.c_max = std::max(e.c_max, r.cost);
    if (e.util.count(r.cost)) continue;
    Bdd uc = m.bdd_false(), over = m.bdd_false();
    for (Value k = 0; k <= budget; ++k) {
      options.deadline.check("building the utility relation");
      const Bdd from = Counter::code(m, e.u.cur, std::uint64_t(k));
      if (k + r.cost <= budget)
        uc |= from & Counter::code(m, e.u.nxt, std::uint64_t(k + r.cost));
      else
        over |= from;
    }
    e.util[r.cost] = uc;
    e.util_coop[r.cost] =
        zero_code ? uc | (over & Counter::code(m, e.u.nxt, std::uint64_t(budget))) : uc;
  }
  return e;
}

/// W* of a value iteration and V* (per cost: the last step's values at (x, t, …)).
struct Values {
  Add w;
  std::map<std::int64_t, Add> v;
  std::uint32_t iterations = 0;
};

/// Phase 3: cooperative values on G^u (min-min; leaves worth their utility).
Values cooperative_values(const Encoding& e, const Layered& utility_graph,
                          const RegretOptions& options) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  if (options.progress) options.progress->phase("cooperative values");
  auto norm_u = [&](const Add& w) {
    return m.ite(utility_graph.leaves, e.u_number, m.ite(utility_graph.expanded, w, m.add_inf()));
  };
  Values out;
  auto coop_step = [&](const Add& w) {
    const Add w1 = m.vector_compose(w, g.dfa_step());
    out.v.clear();
    for (const auto& [c, uc] : e.util_coop) out.v[c] = responses(e, shift(e, w1, uc), false);
    Add best = m.add_inf();
    for (const auto& r : g.robot_relations())
      best = dd::min(best, m.and_abstract(AddOp::min, r.rel, out.v.at(r.cost), g.t_set()));
    return best;
  };
  auto [w, iterations] = iterate(m, coop_step, norm_u, options, "cooperative values");
  out.iterations = iterations;
  if (out.v.empty()) coop_step(w);  // W* = W_0: the lookups still need V*
  out.w = std::move(w);
  return out;
}

/// The enabled robot choices (operator, successor bits t) of one expanded game state x.
struct StateChoices {
  struct Choice {
    std::uint32_t op;
    std::vector<bool> t;
  };
  std::vector<bool> x;
  std::vector<Choice> choices;
};

/// Every game state of the expanded G^u with its enabled robot choices.
std::vector<StateChoices> expanded_choices(const Encoding& e, const Layered& utility_graph,
                                           const dd::VarSet& z_and_u_set,
                                           std::span<const std::uint32_t> robot_ops,
                                           const RegretOptions& options) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  const std::size_t nx = g.x_vars().size();
  std::vector<StateChoices> states;
  std::unordered_map<std::vector<bool>, std::uint32_t> index;
  const Bdd xs = m.exists(utility_graph.expanded, z_and_u_set);
  for (std::uint32_t a : robot_ops) {
    options.deadline.check("best alternatives");
    m.for_each_minterm(g.operator_relation(a) & xs, e.x_and_t, [&](std::span<const bool> bits) {
      std::vector<bool> x(bits.begin(), bits.begin() + std::ptrdiff_t(nx));
      auto [it, fresh] = index.emplace(x, std::uint32_t(states.size()));
      if (fresh) states.push_back(StateChoices{std::move(x), {}});
      states[it->second].choices.push_back(StateChoices::Choice{
          a, std::vector<bool>(bits.begin() + std::ptrdiff_t(nx), bits.end())});
    });
  }
  return states;
}

/// Phase 4's result: per robot operator, best-alternative value → its (x, z, u) set; and
/// the distinct finite values, ascending.
struct Alternatives {
  std::map<std::uint32_t, std::map<Value, Bdd>> sets;
  std::set<Value> finite;
  dd::VarSet z_and_u_set;  ///< its cube is held to the end: see ResponseRelations::b_min
};

/// Phase 4: best alternatives, the explicit loop of §6.3 with cVal looked up in the ADD.
Alternatives best_alternatives(const Encoding& e, const RegretInput& input,
                               const Layered& utility_graph, const Values& coop,
                               std::span<const std::uint32_t> robot_ops,
                               const RegretOptions& options) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  if (options.progress) options.progress->phase("best alternatives");
  std::vector<Var> z_and_u = g.z_vars();
  z_and_u.insert(z_and_u.end(), e.u.cur.begin(), e.u.cur.end());
  Alternatives out;
  out.z_and_u_set = m.var_set(z_and_u);
  const std::size_t nx = g.x_vars().size();
  const std::vector<StateChoices> states =
      expanded_choices(e, utility_graph, out.z_and_u_set, robot_ops, options);
  game::Assignment a(m.num_vars());
  std::vector<bool> z_and_u_bits(z_and_u.size());
  // Per choice of the current game state: best-alternative value -> its (z, u) set; folded
  // into out.sets with the state's x cube once per state (far fewer OR-s than per (s, z, u)).
  std::vector<std::map<Value, Bdd>> local;
  std::uint64_t done = 0;
  for (const StateChoices& s : states) {
    options.deadline.check("best alternatives");
    if (options.progress) options.progress->step(++done, states.size());
    for (std::size_t i = 0; i < nx; ++i) a[g.x_vars()[i]] = s.x[i];
    const Bdd xcube = m.cube(g.x_vars(), s.x);
    local.assign(s.choices.size(), {});
    m.for_each_minterm(m.cofactor(utility_graph.expanded, xcube), z_and_u,
                       [&](std::span<const bool> bits) {
                         for (std::size_t i = 0; i < z_and_u.size(); ++i)
                           a[z_and_u[i]] = z_and_u_bits[i] = bits[i];
                         // The best alternative = min over the other choices of cVal: the smallest
                         // or the second smallest.
                         Value best = kInf, second = kInf;
                         std::size_t best_i = 0;
                         for (std::size_t i = 0; i < s.choices.size(); ++i) {
                           const StateChoices::Choice& ch = s.choices[i];
                           for (std::size_t j = 0; j < nx; ++j) a[g.t_vars()[j]] = ch.t[j];
                           const Value cval = m.eval(coop.v.at(input.arena.cost(ch.op)), a.span());
                           if (cval < best) {
                             second = best;
                             best = cval;
                             best_i = i;
                           } else if (cval < second) {
                             second = cval;
                           }
                         }
                         const Bdd here = m.cube(z_and_u, z_and_u_bits);
                         for (std::size_t i = 0; i < s.choices.size(); ++i) {
                           const Value alternative = i == best_i ? second : best;
                           if (alternative != kInf) out.finite.insert(alternative);
                           Bdd& set = local[i][alternative];
                           set = set.valid() ? set | here : here;
                         }
                       });
    for (std::size_t i = 0; i < s.choices.size(); ++i) {
      for (const auto& [alternative, zset] : local[i]) {
        Bdd& set = out.sets[s.choices[i].op][alternative];
        const Bdd here = xcube & zset;
        set = set.valid() ? set | here : here;
      }
    }
  }
  return out;
}

/// The best-alternative counter's index of a value in `values` (ascending, kInf last).
std::uint64_t alternative_index(const std::vector<Value>& values, Value v) {
  return std::uint64_t(std::lower_bound(values.begin(), values.end(), v) - values.begin());
}

/// Per robot operator: bn = min(b, best alternative(x, z, u)) on the expanded G^u, and the
/// best alternative itself as an ADD (∞ elsewhere).
struct ResponseRelations {
  std::map<std::uint32_t, Bdd> relation;
  std::map<std::uint32_t, Add> alternative;
  /// bn = min(b, v) per best-alternative index v. Held until the solve ends, so that the
  /// kernel's node counters (nodes created, peak) stay those of the engine before it was
  /// split into phases (a diagram freed earlier may be collected and built again).
  std::vector<Bdd> b_min;
};

/// Creates the best-alternative counter b (indices into `values`) and the relations that
/// update it.
ResponseRelations response_relations(Encoding& e, const Alternatives& alternatives,
                                     const std::vector<Value>& values) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  e.b.create(m, bits_for(values.size()));
  e.tbn_set = [&] {
    std::vector<Var> v = g.t_vars();
    v.insert(v.end(), e.b.nxt.begin(), e.b.nxt.end());
    return m.var_set(v);
  }();
  ResponseRelations out;
  std::vector<Bdd>& b_min = out.b_min;
  b_min.resize(values.size());
  for (std::uint64_t v = 0; v < values.size(); ++v) {
    b_min[v] = m.bdd_false();
    for (std::uint64_t i = 0; i < values.size(); ++i)
      b_min[v] |= Counter::code(m, e.b.cur, i) & Counter::code(m, e.b.nxt, std::min(i, v));
  }
  for (const auto& [op, by_value] : alternatives.sets) {
    Bdd r = m.bdd_false();
    Add v = m.add_inf();
    for (const auto& [val, set] : by_value) {
      r |= set & b_min[alternative_index(values, val)];
      v = m.ite(set, m.add_const(val), v);
    }
    out.relation[op] = r;
    out.alternative[op] = v;
  }
  return out;
}

/// The robot relations of G^br per cost: R_a(x, t) ∧ the best-alternative update of a.
std::vector<std::pair<Bdd, std::int64_t>> response_graph_relations(
    const Encoding& e, const ResponseRelations& relations) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  std::vector<std::pair<Bdd, std::int64_t>> out;
  for (const auto& r : g.robot_relations()) {
    Bdd t = m.bdd_false();
    for (std::uint32_t op : r.ops)
      if (auto it = relations.relation.find(op); it != relations.relation.end())
        t |= g.operator_relation(op) & it->second;
    out.emplace_back(t, r.cost);
  }
  return out;
}

/// Leaf regret u − min(u, b) = max(u − b, 0) (0 for b = ∞) over (u, b).
Add regret_leaf_values(const Encoding& e, const std::vector<Value>& values) {
  dd::Manager& m = *e.m;
  Add regret_leaf = m.add_const(0);
  for (std::uint64_t i = 0; i + 1 < values.size(); ++i)
    regret_leaf = m.ite(Counter::code(m, e.b.cur, i),
                        dd::max(e.u_number - m.add_const(values[i]), m.add_const(0)), regret_leaf);
  return regret_leaf;
}

/// Phase 6: min-max on G^br (leaves worth their regret, over budget losing).
Values regret_values(const Encoding& e, const Layered& response_graph, const Add& regret_leaf,
                     const std::vector<std::pair<Bdd, std::int64_t>>& response_rels,
                     const RegretOptions& options) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  if (options.progress) options.progress->phase("regret game");
  auto norm_regret = [&](const Add& w) {
    return m.ite(response_graph.leaves, regret_leaf,
                 m.ite(response_graph.expanded, w, m.add_inf()));
  };
  Values out;
  auto regret_step = [&](const Add& w) {
    const Add w1 = m.vector_compose(w, g.dfa_step());
    out.v.clear();
    for (const auto& [c, uc] : e.util)
      out.v[c] = responses(e, m.permute(shift(e, w1, uc), e.b.swap), true);
    Add best = m.add_inf();
    for (const auto& [rel, cost] : response_rels)
      best = dd::min(best, m.and_abstract(AddOp::min, rel, out.v.at(cost), e.tbn_set));
    return best;
  };
  auto [w, iterations] = iterate(m, regret_step, norm_regret, options, "the regret game");
  if (out.v.empty()) regret_step(w);
  out.iterations = iterations;
  out.w = std::move(w);
  return out;
}

/// The engine's counters; `phase_us` = min budget, utility + coop, best alternatives,
/// best response + regret.
void fill_stats(RegretReport& report, const Encoding& e, const Add& w_regret,
                const std::array<std::uint64_t, 4>& phase_us) {
  dd::Manager& m = *e.m;
  const game::SymbolicGame& g = *e.g;
  const dd::Stats ks = m.stats();
  auto& st = report.stats;
  st.bool_vars = g.num_state_bits() + g.num_dfa_bits() + e.u.cur.size() + e.b.cur.size();
  st.bool_vars_total = m.num_vars();
  st.relations = g.robot_relations().size();
  st.relation_nodes = g.relation_nodes();
  st.product_states = std::uint64_t(g.num_product_states());
  st.value_nodes = m.node_count(w_regret);
  st.peak_nodes = ks.peak_live_nodes;
  st.nodes_created = ks.nodes_created;
  st.gc_count = ks.gc_count;
  st.extra["utility_bits"] = e.u.cur.size();
  st.extra["best_alternative_bits"] = e.b.cur.size();
  st.extra["min_budget_us"] = phase_us[0];
  st.extra["utility_and_coop_us"] = phase_us[1];
  st.extra["best_alternative_us"] = phase_us[2];
  st.extra["best_response_and_regret_us"] = phase_us[3];
}

}  // namespace

std::unique_ptr<RegretSolution> solve_regret_symbolic(const RegretInput& input,
                                                      const RegretOptions& options) {
  const auto t_start = Clock::now();
  Progress* progress = options.progress;
  dd::Manager& m = input.dfa.manager();
  RegretReport report;

  // 1. Min budget, then B.
  solve_min_budget(input, options, report);
  if (report.min_budget == kInf) return std::make_unique<SymbolicRegretSolution>(std::move(report));
  const Value budget = resolve_budget(report.min_budget, options.budget);
  check_unrolled_budget(budget, options.budget, "the symbolic regret engine",
                        "--engine explicit --algorithm fast");
  if (budget >= (Value{1} << 30))
    throw Error(ErrorKind::usage, "budget B = " + std::to_string(budget) +
                                      " is too large for the symbolic regret engine (< 2^30)");
  report.budget = budget;

  const dd::ScopedLimits limits(m, options.node_limit, options.deadline);
  Encoding e = make_encoding(input, options, budget);
  const game::SymbolicGame& g = *e.g;
  std::vector<std::uint32_t> robot_ops = input.arena.robot_ops;
  std::sort(robot_ops.begin(), robot_ops.end());
  robot_ops.erase(std::unique(robot_ops.begin(), robot_ops.end()), robot_ops.end());
  const Degrees degree = degrees(e, robot_ops);

  // 2. Graph of utility.
  const auto t_utility = Clock::now();
  if (progress) progress->phase("graph of utility");
  std::vector<std::pair<Bdd, std::int64_t>> base_rels;
  for (const auto& r : g.robot_relations()) base_rels.emplace_back(r.rel, r.cost);
  const Bdd init_u = g.initial() & Counter::code(m, e.u.cur, 0);
  const Layered utility_graph =
      forward(e, init_u, base_rels, false, options, "the graph of utility");
  report.graph_of_utility = counts(e, utility_graph, degree, e.u_number, {});

  // 3. Cooperative values on G^u.
  const Values coop = cooperative_values(e, utility_graph, options);
  report.iterations.coop = coop.iterations;
  const auto t_alternatives = Clock::now();

  // 4. Best alternatives, and the relations that carry them into b.
  const Alternatives alternatives =
      best_alternatives(e, input, utility_graph, coop, robot_ops, options);
  std::vector<Value> alternative_values(alternatives.finite.begin(), alternatives.finite.end());
  report.best_alternatives = alternative_values;
  alternative_values.push_back(kInf);
  ResponseRelations relations = response_relations(e, alternatives, alternative_values);
  const auto t_response = Clock::now();

  // 5. Graph of best response.
  if (progress) progress->phase("graph of best response");
  const std::vector<std::pair<Bdd, std::int64_t>> response_rels =
      response_graph_relations(e, relations);
  const Bdd init_response =
      init_u & Counter::code(m, e.b.cur, alternative_index(alternative_values, kInf));
  const Layered response_graph =
      forward(e, init_response, response_rels, true, options, "the graph of best response");
  const Add regret_leaf = regret_leaf_values(e, alternative_values);
  report.graph_of_best_response = counts(e, response_graph, degree, regret_leaf, e.b.cur);

  // 6. Min-max on G^br.
  Values regret = regret_values(e, response_graph, regret_leaf, response_rels, options);
  report.iterations.regret = regret.iterations;
  {
    game::Assignment a(m.num_vars());
    const auto s0 = input.arena.initial_state();
    a = g.assignment(s0, input.dfa.initial());
    report.coop_value = m.eval(coop.w, a.span());
    e.b.put(a, e.b.cur, alternative_index(alternative_values, kInf));
    report.regret = m.eval(regret.w, a.span());
  }
  const auto t_end = Clock::now();
  fill_stats(report, e, regret.w,
             {us_between(t_start, t_utility), us_between(t_utility, t_alternatives),
              us_between(t_alternatives, t_response), us_between(t_response, t_end)});
  return std::make_unique<SymbolicRegretSolution>(
      std::move(report), std::move(e), regret.w, std::move(regret.v),
      std::move(relations.alternative), std::move(alternative_values));
}

}  // namespace quasar::synth
