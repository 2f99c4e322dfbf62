// Symbolic engines (monolithic and partitioned TR; value iteration, cost-layered attractor,
// BDD attractor) on the reference's games (REFERENCE-SEMANTICS.md §8.1–8.3): the reference
// numbers, and agreement with the explicit engine at every reachable product state.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.hpp"
#include "game/symbolic_game.hpp"
#include "symbolic_test_util.hpp"
#include "tests/common/workload.hpp"

namespace quasar::synth::symtest {
namespace {

namespace gt = game::testing;
using game::TurnModel;

const dd::Value none = dd::kInf;

// The arch games are the heaviest cases: under the sanitizers only the partitioned relation
// and no cost-layered run (the release build covers both relations and all algorithms).
const std::vector<TrMode> kArchTrs =
    quasar::test::kSanitized ? std::vector<TrMode>{TrMode::partitioned}
                             : std::vector<TrMode>{TrMode::monolithic, TrMode::partitioned};
constexpr bool kArchLayered = !quasar::test::kSanitized;

// The four formulas of the quantitative tests on problem.pddl; `qualitative` swaps in the
// qualitative test's third formula F(p01 & p16 & F(p17 & F(p16))).
std::unique_ptr<ltlf::Dfa> quant_formula(dd::Manager& m, int i, bool qualitative = false) {
  switch (i) {
    case 0:
      return eventually(m, {"p00", "p11"}, [](const Letter& l) { return l[0] && l[1]; });
    case 1:
      return eventually_then(m, "p01", "p17");
    case 2:
      return qualitative ? nested(m, "p01", "p16", "p17") : nested(m, "p11", "p06", "p07");
    default:
      return eventually(m, {"p01", "p11"}, [](const Letter& l) { return l[0] || l[1]; });
  }
}

// F(p00 & p12 & p21) & G(~(p00 & p21) -> ~p12) over {p00, p12, p21} (variant 0), and
// F(((p00 & p21) | (p01 & p20)) & p12) & G(!((p00 & p21) | (p01 & p20)) -> !p12) (variant 1).
std::unique_ptr<ltlf::Dfa> arch_formula(dd::Manager& m, int variant) {
  if (variant == 0) {
    return reach_safe(
        m, {"p00", "p12", "p21"}, [](const Letter& l) { return l[0] && l[1] && l[2]; },
        [](const Letter& l) { return !l[1] || (l[0] && l[2]); });
  }
  auto support = [](const Letter& l) { return (l[0] && l[3]) || (l[1] && l[2]); };
  return reach_safe(
      m, {"p00", "p01", "p20", "p21", "p12"}, [=](const Letter& l) { return support(l) && l[4]; },
      [=](const Letter& l) { return !l[4] || support(l); });
}

GameCase quant_setup(int formula, bool qualitative = false) {
  GameCase s;
  s.arena = franka_arena(gt::quantitative_problem(), 1, true);
  s.dfa = quant_formula(*s.mgr, formula, qualitative);
  s.finish();
  return s;
}

// --- §8.1 quantitative tests -------------------------------------------------------------

TEST(SymbolicEngine, AdversarialReferenceVectors) {
  const dd::Value budget[] = {none, 9, none, 4};
  const std::uint32_t layers[] = {9, 17, 24, 5};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("formula " + std::to_string(i + 1));
    GameCase s = quant_setup(i);
    const Outcome o = compare_engines(s, Objective::minmax);
    EXPECT_EQ(o.value, budget[i]);
    EXPECT_EQ(o.ref_iterations, layers[i]);
  }
}

TEST(SymbolicEngine, CooperativeReferenceVectors) {
  const dd::Value value[] = {8, 5, 10, 4};
  const std::uint32_t layers[] = {13, 13, 13, 5};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("formula " + std::to_string(i + 1));
    GameCase s = quant_setup(i);
    const Outcome o = compare_engines(s, Objective::coop);
    EXPECT_EQ(o.value, value[i]);
    EXPECT_EQ(o.ref_iterations, layers[i]);
  }
}

TEST(SymbolicEngine, QualitativeReferenceVectors) {
  const std::uint32_t layers[] = {9, 9, 16, 4};
  const bool winning[] = {false, true, true, true};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("formula " + std::to_string(i + 1));
    GameCase s = quant_setup(i, true);
    const Outcome o = compare_engines(s, Objective::qual);
    EXPECT_EQ(o.value, winning[i] ? 0 : none);
    EXPECT_EQ(o.ref_iterations, layers[i]);
  }
}

// --- §8.1 arch tests -----------------------------------------------------------------------

TEST(SymbolicEngine, ArchAdversarialAndCooperative) {
  const gt::FrankaProblem problems[] = {gt::arch1_problem(), gt::arch2_problem()};
  const dd::Value budget[] = {12, none};
  const std::uint32_t adv_layers[] = {17, 3};
  const dd::Value coop[] = {12, 12};
  const std::uint32_t coop_layers[] = {20, 16};
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("arch" + std::to_string(i + 1));
    GameCase s;
    s.arena = franka_arena(problems[i], 1, true);
    s.dfa = arch_formula(*s.mgr, 0);
    s.finish();
    const Outcome a = compare_engines(s, Objective::minmax, kArchTrs, kArchLayered);
    EXPECT_EQ(a.value, budget[i]);
    EXPECT_EQ(a.ref_iterations, adv_layers[i]);
    const Outcome c = compare_engines(s, Objective::coop, kArchTrs, kArchLayered);
    EXPECT_EQ(c.value, coop[i]);
    EXPECT_EQ(c.ref_iterations, coop_layers[i]);
  }
}

TEST(SymbolicEngine, ArchQualitative) {
  for (int v = 0; v < 2; ++v) {
    SCOPED_TRACE("arch formula " + std::to_string(v + 1));
    GameCase s;
    s.arena = franka_arena(gt::arch1_problem(), 1, true);
    s.dfa = arch_formula(*s.mgr, v);
    s.finish();
    const Outcome o = compare_engines(s, Objective::qual, kArchTrs, false);
    EXPECT_EQ(o.value, 0);
    EXPECT_EQ(o.ref_iterations, 12u);
  }
}

// --- §8.1 bounded (alternating, K = 3) qualitative tests ------------------------------------

TEST(SymbolicEngine, BoundedQualitative) {
  const std::uint32_t layers[] = {38, 35, 46, 7};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("formula " + std::to_string(i + 1));
    GameCase s;
    s.arena = franka_arena(gt::bounded_problem(), 1, true, TurnModel::alternating, 3u);
    s.dfa = quant_formula(*s.mgr, i);
    s.finish();
    const Outcome o = compare_engines(s, Objective::qual);
    EXPECT_EQ(o.value, 0);
    EXPECT_EQ(o.ref_iterations, layers[i]);
  }
}

TEST(SymbolicEngine, BoundedArchQualitative) {
  for (int v = 0; v < 2; ++v) {
    SCOPED_TRACE("arch formula " + std::to_string(v + 1));
    GameCase s;
    s.arena = franka_arena(gt::bounded_arch_problem(), 1, true, TurnModel::alternating, 3u);
    s.dfa = arch_formula(*s.mgr, v);
    s.finish();
    const Outcome o = compare_engines(s, Objective::qual, kArchTrs, false);
    EXPECT_EQ(o.value, 0);
    EXPECT_EQ(o.ref_iterations, 42u);
  }
}

// --- §8.2 / §8.3 min budgets with weights (1 in the human region, f outside) ---------------

TEST(SymbolicEngine, RegretMinBudgets) {
  struct Case {
    const char* name;
    gt::FrankaProblem problem;
    std::int64_t f;
    bool formula_f_p00;  // F(p00) instead of F(p01) | F(p17)
    dd::Value budget;
  };
  const Case cases[] = {
      {"problem f=2", gt::regret_problem(), 2, false, 8},
      {"problem f=3", gt::regret_problem(), 3, false, 12},
      {"problem_1 f=3", gt::regret_problem_1(), 3, false, 4},
      {"problem_1 F(p00) f=3", gt::regret_problem_1(), 3, true, 1},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    GameCase s;
    s.arena = franka_arena(c.problem, c.f, false);
    if (c.formula_f_p00) {
      s.dfa = eventually(*s.mgr, {"p00"}, [](const Letter& l) { return l[0]; });
    } else {
      s.dfa = eventually(*s.mgr, {"p01", "p17"}, [](const Letter& l) { return l[0] || l[1]; });
    }
    s.finish();
    const Outcome o = compare_engines(s, Objective::minmax);
    EXPECT_EQ(o.value, c.budget);
  }
}

TEST(SymbolicEngine, IrosVaryingBoxesP00) {
  GameCase s;
  s.arena = franka_arena(gt::iros_boxes_p00(), 3, false);
  s.dfa = eventually(*s.mgr, {"p01"}, [](const Letter& l) { return l[0]; });
  s.finish();
  const Outcome o = compare_engines(s, Objective::minmax);
  EXPECT_EQ(o.value, 12);
  EXPECT_EQ(o.ref_iterations, 12u);  // §8.3: min-max fixed point at 12 layers
}

// --- encoding --------------------------------------------------------------------------------

TEST(SymbolicGame, EncodingSizesAndReachability) {
  GameCase s = quant_setup(1);
  game::SymbolicGame g(s.arena, *s.dfa, s.view.props, game::TrMode::partitioned);
  // robot: |{else} ∪ L|·2 + |O| = 12 values -> 4 bits; boxes: |L| + 2 = 6 values -> 3 bits each.
  EXPECT_EQ(g.num_state_bits(), 4u + 3u + 3u);
  EXPECT_EQ(g.num_dfa_bits(), 2u);  // 3 DFA states
  EXPECT_EQ(g.robot_relations().size(), s.arena.robot_ops.size());
  const std::set<std::uint32_t> in_product(s.product->game_state.begin(),
                                           s.product->game_state.end());
  EXPECT_EQ(g.num_game_states(), double(in_product.size()));
  EXPECT_EQ(g.count_game_states(g.game_reachable()), double(s.game->graph.num_states()));
  EXPECT_EQ(g.num_product_states(), double(s.product->graph.num_states()));
  game::SymbolicGame mono(s.arena, *s.dfa, s.view.props, game::TrMode::monolithic);
  EXPECT_EQ(mono.robot_relations().size(), 1u);  // unit costs
  // Robot successors by the relation equal the explicit game's.
  const auto& gg = s.game->graph;
  for (std::uint32_t st = 0; st < gg.num_states(); ++st) {
    const auto vals = state_of(*s.game, st);
    for (auto c = gg.choice_begin[st]; c < gg.choice_begin[st + 1]; ++c) {
      const auto t = g.robot_successor(vals, gg.choice_op[c]);
      ASSERT_TRUE(t.has_value());
      // The pass response (first) leads to t itself.
      ASSERT_EQ(gg.resp_op[gg.resp_begin[c]], game::kNoMove);
      EXPECT_EQ(*t, state_of(*s.game, gg.resp_target[gg.resp_begin[c]]));
    }
  }
}

// The framed relations are the full ones with the frame conditions quantified away: for
// every robot relation R(x, t_W) ∧ [t = x outside W] = R_a(x, t), and per robot write set W
// ∃ t outside W. (H(x, t, y) ∧ [t = x outside W]) = ∨_M H_{W,M}(x, t_W, y_M) ∧ [y = base
// outside M] (base: t on W, x elsewhere; alternating: x) — where R_W holds (HumanRestrict
// conjoin: exactly that; simplify: equal there; none: everywhere). Also the same reachable
// product.
void expect_framed_equals_full(const GameCase& s, TrMode tr, game::HumanParts parts,
                               game::HumanRestrict restrict) {
  game::SymbolicGameOptions go{tr, game::RelationForm::framed, parts};
  go.human_restrict = restrict;
  game::SymbolicGame g(s.arena, *s.dfa, s.view.props, go);
  game::SymbolicGame full(s.arena, *s.dfa, s.view.props, {tr, game::RelationForm::full, parts});
  dd::Manager& m = g.manager();
  const std::uint32_t nvars = std::uint32_t(s.arena.state_domain_sizes().size());
  auto has = [](const std::vector<std::uint32_t>& w, std::uint32_t v) {
    return std::find(w.begin(), w.end(), v) != w.end();
  };
  // ∧ over the bits of the variables with keep(v) false: a_b <-> b_b.
  auto frame = [&](const std::vector<dd::Var>& a, auto copy_of, auto skip) {
    dd::Bdd r = m.bdd_true();
    for (std::uint32_t v = 0; v < nvars; ++v) {
      if (skip(v)) continue;
      const std::vector<dd::Var>& b = copy_of(v);
      for (std::uint32_t i = 0; i < g.num_bits(v); ++i) {
        const std::uint32_t k = g.first_bit(v) + i;
        r &= m.var(a[k]).xnor(m.var(b[k]));
      }
    }
    return r;
  };
  const auto& x = g.x_vars();
  const auto& t = g.t_vars();
  const auto& y = g.y_vars();
  ASSERT_FALSE(g.framed_relations().empty());
  // Per full relation (one per operator or per cost): the framed relations of its cost.
  for (const auto& rr : g.robot_relations()) {
    dd::Bdd u = m.bdd_false();
    std::vector<std::uint32_t> ops;
    for (const auto& fr : g.framed_relations()) {
      if (fr.cost != rr.cost) continue;
      if (tr == TrMode::partitioned && fr.ops != rr.ops) continue;
      const auto& w = g.framed_groups().at(fr.group).writes;
      const dd::Bdd fx = frame(
          t, [&](std::uint32_t) -> const auto& { return x; },
          [&](std::uint32_t v) { return has(w, v); });
      u |= fr.rel & fx;
      ops.insert(ops.end(), fr.ops.begin(), fr.ops.end());
      for (std::uint32_t a : fr.ops) EXPECT_EQ(g.group_of(a), fr.group);
    }
    std::sort(ops.begin(), ops.end());
    EXPECT_EQ(ops, rr.ops);
    EXPECT_TRUE(u == rr.rel) << "robot relation of cost " << rr.cost;
  }
  const bool alternating = s.arena.turns == game::TurnModel::alternating;
  for (const auto& grp : g.framed_groups()) {
    const auto& w = grp.writes;
    std::vector<dd::Var> t_out;
    for (std::uint32_t v = 0; v < nvars; ++v)
      if (!has(w, v))
        for (std::uint32_t i = 0; i < g.num_bits(v); ++i) t_out.push_back(t[g.first_bit(v) + i]);
    const dd::Bdd fx = frame(
        t, [&](std::uint32_t) -> const auto& { return x; },
        [&](std::uint32_t v) { return has(w, v); });
    const dd::Bdd expected = m.exists(g.human() & fx, m.var_set(t_out));
    dd::Bdd got = m.bdd_false();
    for (const auto& h : grp.human) {
      const dd::Bdd fy = frame(
          y, [&](std::uint32_t v) -> const auto& { return !alternating && has(w, v) ? t : x; },
          [&](std::uint32_t v) { return has(h.writes, v); });
      got |= h.rel & fy;
    }
    const dd::Bdd want = restrict == game::HumanRestrict::none ? expected : expected & grp.robot;
    if (restrict == game::HumanRestrict::simplify) got &= grp.robot;
    EXPECT_TRUE(got == want) << "human relation of a robot write set of size " << w.size();
  }
  EXPECT_EQ(g.num_product_states(), full.num_product_states());
  EXPECT_EQ(g.reach_layers(), full.reach_layers());
  EXPECT_EQ(g.count_game_states(g.game_reachable()), full.count_game_states(full.game_reachable()));
  // Robot successors by both forms agree.
  const auto& gg = s.game->graph;
  for (std::uint32_t st = 0; st < gg.num_states(); st += 7) {
    const auto vals = state_of(*s.game, st);
    for (std::uint32_t a : s.arena.robot_ops)
      EXPECT_EQ(g.robot_successor(vals, a), full.robot_successor(vals, a));
  }
}

// Every HumanParts mode (a frame condition dropped from the merged human parts was caught
// only by game 830 of 1000 of the random test before: issue 20's mutation audit), each with
// the default restriction of the human parts to the robot's moves, and the other two
// restrictions with the automatic parts.
TEST(SymbolicGame, FramedRelationsEqualFullOnes) {
  for (auto tr : {TrMode::partitioned, TrMode::monolithic})
    for (auto parts :
         {game::HumanParts::automatic, game::HumanParts::split, game::HumanParts::merged}) {
      SCOPED_TRACE(tr == TrMode::partitioned ? "per operator" : "per cost");
      SCOPED_TRACE(parts == game::HumanParts::split    ? "human parts split"
                   : parts == game::HumanParts::merged ? "human parts merged"
                                                       : "human parts automatic");
      const auto check = [&](const GameCase& s) {
        expect_framed_equals_full(s, tr, parts, game::HumanRestrict::conjoin);
        if (parts != game::HumanParts::automatic) return;
        for (auto r : {game::HumanRestrict::simplify, game::HumanRestrict::none}) {
          SCOPED_TRACE(r == game::HumanRestrict::simplify ? "human simplified against R_W"
                                                          : "human unrestricted");
          expect_framed_equals_full(s, tr, parts, r);
        }
      };
      {
        SCOPED_TRACE("quantitative, reactive");
        GameCase s = quant_setup(1);
        check(s);
      }
      {
        SCOPED_TRACE("arch, weights, reactive");
        GameCase s;
        s.arena = franka_arena(gt::arch1_problem(), 3, false);
        s.dfa = arch_formula(*s.mgr, 0);
        s.finish();
        check(s);
      }
      {
        SCOPED_TRACE("sequential");
        GameCase s;
        s.arena = franka_arena(gt::quantitative_problem(), 1, true, TurnModel::sequential);
        s.dfa = quant_formula(*s.mgr, 2);
        s.finish();
        check(s);
      }
      {
        SCOPED_TRACE("alternating, bound 3");
        GameCase s;
        s.arena = franka_arena(gt::bounded_problem(), 1, true, TurnModel::alternating, 3u);
        s.dfa = quant_formula(*s.mgr, 0);
        s.finish();
        check(s);
      }
      {
        SCOPED_TRACE("reactive, bound 2");
        GameCase s;
        s.arena = franka_arena(gt::quantitative_problem(), 1, true, TurnModel::reactive, 2u);
        s.dfa = quant_formula(*s.mgr, 3);
        s.finish();
        check(s);
      }
    }
}

TEST(SymbolicGame, MissingPropositionIsAnError) {
  GameCase s = quant_setup(0);
  std::vector<game::Proposition> props = {s.view.props[0]};
  EXPECT_THROW(solve_symbolic(s.arena, *s.dfa, props), Error);
}

TEST(SymbolicEngine, LimitsThrowAndAreRemoved) {
  GameCase s;
  s.arena = franka_arena(gt::arch1_problem(), 1, true);
  s.dfa = arch_formula(*s.mgr, 0);
  s.finish();
  SymbolicOptions o;
  o.node_limit = 2000;
  try {
    (void)solve_symbolic(s.arena, *s.dfa, s.view.props, o);
    ADD_FAILURE() << "node limit not reached";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::node_limit);
  }
  SymbolicOptions d;
  d.deadline = Deadline::after_seconds(0.0);
  try {
    (void)solve_symbolic(s.arena, *s.dfa, s.view.props, d);
    ADD_FAILURE() << "deadline not reached";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit);
  }
  // The limits are gone: the same manager solves normally afterwards.
  auto sol = solve_symbolic(s.arena, *s.dfa, s.view.props);
  EXPECT_EQ(sol->initial_value(), 12);
}

}  // namespace
}  // namespace quasar::synth::symtest
