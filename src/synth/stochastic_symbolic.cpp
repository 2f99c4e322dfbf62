// The symbolic engine of the stochastic human (rows stochastic-symbolic-*, synth/registry.cpp).
//
// A documented alternative to ADDs with rational leaves (the kernel's leaves are 64-bit
// integers): on the encoded game x DFA (game::SymbolicGame, full relations R_a(x, t) and
// H(x, t, y)) the engine computes
//  1. the almost-sure region on BDDs: the greatest fixed point of positive attractors over
//     the robot choices whose positive-probability outcomes stay in the set (pass t when
//     P < 1 or no response exists; every y with H(x, t, y) when P > 0);
//  2. a fixed-point value iteration on ADDs: values scaled by S = 2^20, the human's average
//     taken with floor division (dd::AddOp::div), from 0 upwards. Every step rounds down and
//     the Bellman operator is monotone, so the fixed point reached is a lower bound of the
//     exact value (S x expected energy; S x probability for --objective probability, whose
//     recursion over the energy spent runs backwards from B). The ADD model gives every
//     distinct response y of (x, t) the same share of P (uniform; schema weights are not
//     read there), so the bound is one of the explicit model exactly when the weights are
//     uniform and no two human moves of one choice reach the same state;
//  3. the certification: the per-state robot operator of least (expected) ADD value is
//     the proposed strategy, mapped to the reachable product's MDP and handed to the exact
//     strict-improvement policy iteration as its first policy (kept where no state
//     improves: `proposal_optimal`); probability: the exact backward recursion.
// So the reported value is exact (precision 0) and the ADD fixed point is reported next to
// it (`symbolic.lower_bound`). The alternating turn model (no pass) is not encoded here.
#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.hpp"
#include "dd/scoped_limits.hpp"
#include "game/symbolic_game.hpp"
#include "synth/registry.hpp"
#include "synth/stochastic.hpp"

namespace quasar::synth {
namespace {

using dd::Add;
using dd::AddOp;
using dd::Bdd;
using dd::Value;

constexpr Value kScale = Value(1) << 20;

/// P as pn / pd for the ADDs: exact when P's denominator is at most 10^4, else P rounded
/// to a multiple of 2^-16 (`exact` false; the ADD model then is not the explicit one).
struct ScaledP {
  Value pn = 1, pd = 2;
  bool exact = true;
};

ScaledP scaled_probability(const Rational& p) {
  for (Value d = 1; d <= 10000; ++d) {
    const Rational r = p * Rational(d);
    if (r.is_integer()) return {Value(std::llround(r.to_double())), d, true};
  }
  return {Value(std::llround(p.to_double() * 65536.0)), 65536, false};
}

class StochasticAdds {
 public:
  StochasticAdds(const game::SymbolicGame& g, const ScaledP& p)
      : g_(g), m_(g.manager()), domain_(g.reachable()), pn_(p.pn), pd_(p.pd) {
    goal_ = domain_ & g.accepting();
    const Bdd& h = g.human();
    has_human_ = m_.exists(h, g.y_set());
    h01_ = m_.add_from_bdd(h);
    n_ = m_.abstract(AddOp::plus, h01_, g.y_set());
    den_ = m_.ite(has_human_, m_.apply(AddOp::times, n_, m_.add_const(pd_)), m_.add_const(1));
    for (std::size_t i = 0; i < g.robot_relations().size(); ++i)
      for (std::uint32_t op : g.robot_relations()[i].ops) rel_of_op_[op] = i;
  }

  const Bdd& domain() const { return domain_; }
  const Bdd& goal() const { return goal_; }

  /// The almost-sure region over (x, z), and the rounds of its outer fixed point.
  Bdd almost_sure(std::uint32_t& rounds, const Deadline& deadline) const {
    Bdd region = domain_;
    for (rounds = 1;; ++rounds) {
      deadline.check("the symbolic almost-sure region");
      const Bdd stays = outcomes_in(region, true);
      Bdd attr = goal_;
      for (;;) {
        const Bdd next = attr | (pre(stays & outcomes_in(attr, false)) & region & !goal_);
        if (next == attr) break;
        attr = next;
      }
      if (attr == region) return region;
      region = attr;
    }
  }

  /// Per robot relation: Q_a(x, z) = S c_a + the human's average of v after a.
  std::vector<Add> q_values(const Add& v, bool maximize) const {
    const Add mix = average(v);
    std::vector<Add> q;
    for (const auto& r : g_.robot_relations()) {
      const Add after = m_.and_abstract(maximize ? AddOp::max : AddOp::min, r.rel, mix, g_.t_set());
      q.push_back(maximize ? after : m_.apply(AddOp::plus, after, m_.add_const(kScale * r.cost)));
    }
    return q;
  }

  /// The expected energy's fixed point (scaled, from below) on `region`.
  Add expected(const Bdd& region, std::uint32_t& rounds, const Deadline& deadline) const {
    const Add zero = m_.add_const(0), inf = m_.add_inf();
    Add v = m_.ite(region, zero, inf);
    for (rounds = 1;; ++rounds) {
      if ((rounds & 15) == 0) deadline.check("the symbolic expected-energy iteration");
      Add best = inf;
      for (const Add& q : q_values(v, false)) best = dd::min(best, q);
      const Add next = m_.ite(goal_, zero, m_.ite(region, best, inf));
      if (next == v) return v;
      v = next;
    }
  }

  /// The probability to finish within `budget` from energy spent 0 (scaled, from below).
  Add budget_probability(std::int64_t budget, const Deadline& deadline) const {
    const Add zero = m_.add_const(0), one = m_.add_const(kScale);
    std::vector<Add> level(std::size_t(budget) + 1);
    const auto& rels = g_.robot_relations();
    std::vector<Add> mix(level.size());
    for (std::int64_t e = budget; e >= 0; --e) {
      deadline.check("the symbolic budget recursion");
      Add best = zero;
      for (const auto& r : rels) {
        const std::int64_t after = e + r.cost;
        if (after > budget) continue;
        if (!mix[std::size_t(after)].valid())
          mix[std::size_t(after)] = average(level[std::size_t(after)]);
        best =
            dd::max(best, m_.and_abstract(AddOp::max, r.rel, mix[std::size_t(after)], g_.t_set()));
      }
      level[std::size_t(e)] = m_.ite(goal_, one, m_.ite(domain_, best, zero));
    }
    return level[0];
  }

  /// The ADD relation of a robot operator (index into robot_relations()).
  std::size_t relation_of(std::uint32_t op) const { return rel_of_op_.at(op); }

 private:
  /// The (x, t, z) whose positive-probability successors all (`all`) / some lie in `set`.
  Bdd outcomes_in(const Bdd& set, bool all) const {
    const Bdd su = m_.vector_compose(set, g_.dfa_step());
    const Bdd st = m_.permute(su, g_.swap_xt()), sy = m_.permute(su, g_.swap_xy());
    const Bdd pass = pn_ < pd_ ? m_.bdd_true() : !has_human_;
    const bool intervene = pn_ > 0;
    if (all) {
      Bdd ok = (!pass) | st;
      if (intervene) ok &= !m_.and_exists(g_.human(), !sy, g_.y_set());
      return ok;
    }
    Bdd some = pass & st;
    if (intervene) some |= m_.and_exists(g_.human(), sy, g_.y_set());
    return some;
  }

  /// Robot predecessors: (x, z) with a robot operator to some (x, t, z) in `xtz`.
  Bdd pre(const Bdd& xtz) const {
    Bdd out = m_.bdd_false();
    for (const auto& r : g_.robot_relations()) out |= m_.and_exists(r.rel, xtz, g_.t_set());
    return out;
  }

  /// (x, t, z) -> floor(((1 - P) n v(t) + P sum_y v(y)) / n) (v(t) where no response).
  Add average(const Add& v) const {
    const Add u = m_.vector_compose(v, g_.dfa_step());
    const Add ut = m_.permute(u, g_.swap_xt()), uy = m_.permute(u, g_.swap_xy());
    const Add sum = m_.abstract(AddOp::plus, m_.apply(AddOp::times, h01_, uy), g_.y_set());
    const Add pass =
        m_.apply(AddOp::times, m_.add_const(pd_ - pn_), m_.apply(AddOp::times, n_, ut));
    const Add mixed = m_.apply(AddOp::plus, pass, m_.apply(AddOp::times, m_.add_const(pn_), sum));
    return m_.ite(has_human_, m_.apply(AddOp::div, mixed, den_), ut);
  }

  const game::SymbolicGame& g_;
  dd::Manager& m_;
  Bdd domain_, goal_, has_human_;
  Add h01_, n_, den_;
  Value pn_, pd_;
  std::map<std::uint32_t, std::size_t> rel_of_op_;
};

std::unique_ptr<game::SymbolicGame> stochastic_symbolic_game(const SolveInput& in,
                                                             const SolveSettings& s) {
  if (in.arena.turns == game::TurnModel::alternating)
    throw Error(ErrorKind::usage,
                "the symbolic engine of --objective expected / probability encodes the reactive "
                "and sequential turn models only (alternating: use --engine explicit)");
  if (!s.human) throw Error(ErrorKind::internal, "stochastic row: no human distribution");
  game::SymbolicGameOptions go;
  go.tr = TrMode::partitioned;
  go.form = game::RelationForm::full;
  return std::make_unique<game::SymbolicGame>(in.arena, in.dfa, in.dfa_view.props, go, s.deadline);
}

/// The product state's assignment (its game state's values and DFA state).
game::Assignment product_assignment(const game::SymbolicGame& g, const game::ExplicitGame& game,
                                    const game::ProductGame& product, std::uint32_t p) {
  return g.assignment(game.values(product.game_state[p]), product.dfa_state[p]);
}

/// Whether the ADD model is the explicit MDP: P exact, uniform weights, and no two
/// responses of one robot choice reaching the same product state (the relation H lists a
/// state once; the MDP adds the probabilities of the moves that reach it).
bool adds_are_the_model(const game::ProductGame& product, const HumanDistribution& human,
                        const ScaledP& p) {
  if (!p.exact) return false;
  for (const auto& [name, w] : human.weights)
    if (w != Rational(1)) return false;
  const game::GameGraph& g = product.graph;
  std::vector<std::uint32_t> targets;
  for (std::uint32_t c = 0; c < g.num_choices(); ++c) {
    targets.assign(g.resp_target.begin() + g.resp_begin[c],
                   g.resp_target.begin() + g.resp_begin[c + 1]);
    std::sort(targets.begin(), targets.end());
    if (std::adjacent_find(targets.begin(), targets.end()) != targets.end()) return false;
  }
  return true;
}

}  // namespace

void solve_stochastic_symbolic_expected(const SolveInput& in, const SolveSettings& s,
                                        SolveOutput& out) {
  SymbolicStochasticReport rep;
  std::vector<std::uint32_t> proposal;
  // The reachable product and its MDP first: the proposal is a product choice per state.
  stochastic_product_row(in, s, out);
  {
    PhaseTimer t(out.times, "symbolic", s.progress);
    dd::ScopedLimits limits(in.dfa.manager(), s.node_limit, s.deadline);
    const auto g = stochastic_symbolic_game(in, s);
    const ScaledP sp = scaled_probability(s.human->intervention);
    const StochasticAdds adds(*g, sp);
    const Bdd region = adds.almost_sure(rep.region_rounds, s.deadline);
    rep.almost_sure_states = g->count_product_states(region);
    const Add v = adds.expected(region, rep.value_rounds, s.deadline);
    const std::vector<Add> q = adds.q_values(v, false);
    dd::Manager& m = g->manager();
    const Value v0 = m.eval(v, g->assignment(in.arena.initial_state(), in.dfa.initial()).span());
    if (v0 != dd::kInf) rep.lower_bound = Rational(v0, kScale);
    rep.exact_model = adds_are_the_model(*out.product, *s.human, sp);
    const game::GameGraph& graph = out.product->graph;
    proposal.assign(graph.num_states(), kNoChoice);
    for (std::uint32_t p = 0; p < graph.num_states(); ++p) {
      if (out.product->accepting[p] || graph.choice_begin[p] == graph.choice_begin[p + 1]) continue;
      const game::Assignment a = product_assignment(*g, *in.game, *out.product, p);
      Value best = dd::kInf;
      for (std::uint32_t c = graph.choice_begin[p]; c < graph.choice_begin[p + 1]; ++c) {
        const Value qc = m.eval(q[adds.relation_of(graph.choice_op[c])], a.span());
        if (qc < best) {
          best = qc;
          proposal[p] = c;
        }
      }
    }
  }
  PhaseTimer t(out.times, "solve", s.progress);
  StochasticOptions so{s.deadline};
  so.proposal = &proposal;
  out.expected = solve_expected(*out.mdp, so);
  rep.proposal_optimal = out.expected->policy_iterations == 1;
  out.expected->symbolic = rep;
}

void solve_stochastic_symbolic_budget(const SolveInput& in, const SolveSettings& s,
                                      SolveOutput& out) {
  if (!s.budget.budget)
    throw Error(ErrorKind::usage, "--objective probability needs --budget B (the energy budget)");
  SymbolicStochasticReport rep;
  stochastic_product_row(in, s, out);
  {
    PhaseTimer t(out.times, "symbolic", s.progress);
    dd::ScopedLimits limits(in.dfa.manager(), s.node_limit, s.deadline);
    const auto g = stochastic_symbolic_game(in, s);
    const ScaledP sp = scaled_probability(s.human->intervention);
    const StochasticAdds adds(*g, sp);
    const Add v = adds.budget_probability(*s.budget.budget, s.deadline);
    rep.value_rounds = std::uint32_t(*s.budget.budget + 1);
    const Value v0 =
        g->manager().eval(v, g->assignment(in.arena.initial_state(), in.dfa.initial()).span());
    rep.lower_bound = Rational(v0, kScale);
    rep.exact_model = adds_are_the_model(*out.product, *s.human, sp);
  }
  PhaseTimer t(out.times, "solve", s.progress);
  out.budget_probability =
      solve_budget_probability(*out.mdp, *s.budget.budget, StochasticOptions{s.deadline});
  out.budget_probability->symbolic = rep;
}

}  // namespace quasar::synth
