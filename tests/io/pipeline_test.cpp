// The whole pipeline (scenario → arena → DFA → product → explicit engines → checker) on the
// reference's test problems: every vector of REFERENCE-SEMANTICS.md §8.1, the min budgets of
// §8.2 and §8.3. The numbers are the reference's; they are written here, not read from the
// example files (which state them too, for the e2e tests).
#include "io/pipeline.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <span>
#include <string>

#include "io/scenario.hpp"
#include "synth/explicit.hpp"
#include "tests/common/workload.hpp"

namespace {

using quasar::dd::kInf;
using quasar::io::RunOptions;
using quasar::io::Scenario;
using quasar::synth::Objective;

// Release build only (not compiled under the sanitizers, so no skipped test counts as
// passing): the larger IROS'23 instances, and the arch vectors on the symbolic engine.
// docs/testing.md lists every such test.

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

struct Vector {
  std::string file;
  std::optional<std::int64_t> value;  // nullopt = no winning strategy
  std::optional<std::uint32_t> iterations;
};

void run_vector(const Vector& v, quasar::io::Algorithm alg = quasar::io::Algorithm::vi,
                bool all_optimal = false,
                quasar::synth::Engine engine = quasar::synth::Engine::explicit_state) {
  SCOPED_TRACE(v.file + " " + quasar::settings::name(engine) + " " + quasar::settings::name(alg));
  Scenario sc = quasar::io::load_scenario(example(v.file));
  sc.algorithm = alg;
  sc.engine = engine;
  RunOptions ro;
  ro.verify = true;
  ro.all_optimal = all_optimal;
  auto r = quasar::io::run_pipeline(sc, ro);
  const auto val = r->solution->initial_value();
  if (v.value) {
    EXPECT_EQ(val, *v.value);
  } else {
    EXPECT_EQ(val, kInf);
  }
  if (v.iterations && alg == quasar::io::Algorithm::vi) {
    EXPECT_EQ(r->solution->iterations(), *v.iterations);
  }
  ASSERT_TRUE(r->check.has_value());
  EXPECT_TRUE(r->check->ok) << r->check->message;
  if (v.value && sc.objective != Objective::qual) {
    EXPECT_EQ(r->check->achieved, *v.value);
    EXPECT_TRUE(r->check->optimality_certified) << r->check->message;
  }
}

// The same vector from the PDDL and LTLf text on the symbolic engine: value iteration
// (the reference's counts) and the cost-layered attractor (values only; its counts are
// layers).
// The arch games take a second of CPU each on the symbolic engine: release build only.
bool symbolic_here(const Vector& v) {
#if QUASAR_TEST_SANITIZED
  return v.file.find("arch") == std::string::npos;
#else
  (void)v;
  return true;
#endif
}

void run_symbolic(const Vector& v) {
  if (!symbolic_here(v)) return;
  run_vector(v, quasar::io::Algorithm::vi, false, quasar::synth::Engine::symbolic);
  run_vector(v, quasar::io::Algorithm::cost_layered, false, quasar::synth::Engine::symbolic);
}

// §8.1 min-max: budgets [none, 9, none, 4], arch [12, none]; layers [9,17,24,5], arch [17,3].
TEST(ReferenceVectors, MinMaxGames) {
  for (const Vector& v : std::vector<Vector>{{"tests/games/minmax-1.json", std::nullopt, 9},
                                             {"tests/games/minmax-2.json", 9, 17},
                                             {"tests/games/minmax-3.json", std::nullopt, 24},
                                             {"tests/games/minmax-4.json", 4, 5},
                                             {"tests/games/minmax-arch1.json", 12, 17},
                                             {"tests/games/minmax-arch2.json", std::nullopt, 3}}) {
    run_vector(v);
    run_vector(v, quasar::io::Algorithm::dijkstra);
    run_symbolic(v);
  }
}

// §8.1 cooperative: [8,5,10,4], arch [12,12]; layers [13,13,13,5], arch [20,16].
TEST(ReferenceVectors, CooperativeGames) {
  for (const Vector& v : std::vector<Vector>{{"tests/games/coop-1.json", 8, 13},
                                             {"tests/games/coop-2.json", 5, 13},
                                             {"tests/games/coop-3.json", 10, 13},
                                             {"tests/games/coop-4.json", 4, 5},
                                             {"tests/games/coop-arch1.json", 12, 20},
                                             {"tests/games/coop-arch2.json", 12, 16}}) {
    run_vector(v);
    run_vector(v, quasar::io::Algorithm::dijkstra);
    run_symbolic(v);
  }
}

// §8.1 qualitative stop layers [9,9,16,4] (the first has no winning strategy), arch [12,12].
TEST(ReferenceVectors, QualitativeGames) {
  for (const Vector& v : std::vector<Vector>{{"tests/games/qual-1.json", std::nullopt, 9},
                                             {"tests/games/qual-2.json", 0, 9},
                                             {"tests/games/qual-3.json", 0, 16},
                                             {"tests/games/qual-4.json", 0, 4},
                                             {"tests/games/qual-arch1.json", 0, 12},
                                             {"tests/games/qual-arch2.json", 0, 12}}) {
    run_vector(v, quasar::io::Algorithm::vi, true);
    if (symbolic_here(v))
      run_vector(v, quasar::io::Algorithm::vi, true, quasar::synth::Engine::symbolic);
  }
}

// §8.1 bounded (alternating, K = 3) qualitative stop layers [38,35,46,7], arch [42,42].
TEST(ReferenceVectors, BoundedQualitativeGames) {
  for (const Vector& v : std::vector<Vector>{{"tests/bounded/qual-1.json", 0, 38},
                                             {"tests/bounded/qual-2.json", 0, 35},
                                             {"tests/bounded/qual-3.json", 0, 46},
                                             {"tests/bounded/qual-4.json", 0, 7},
                                             {"tests/bounded/qual-arch1.json", 0, 42},
                                             {"tests/bounded/qual-arch2.json", 0, 42}}) {
    run_vector(v);
    if (symbolic_here(v))
      run_vector(v, quasar::io::Algorithm::vi, false, quasar::synth::Engine::symbolic);
  }
}

// §8.2 min budgets: 8 (f=2), 12 (f=3) on the regret test problem, 4 on problem_1, and 1 for
// F(p00) on problem_1 (the initial label is never read).
TEST(ReferenceVectors, RegretMinBudgets) {
  for (const Vector& v : std::vector<Vector>{{"tests/regret/min-budget-f2.json", 8, std::nullopt},
                                             {"tests/regret/min-budget-f3.json", 12, std::nullopt},
                                             {"tests/regret/issue3.json", 4, std::nullopt},
                                             {"tests/regret/issue3-p00.json", 1, std::nullopt}})
    run_vector(v, quasar::io::Algorithm::vi, true);
}

// §8.3 IROS'23 min budgets (f = 3) and the measured min-max layer counts (simple 12,
// varying_boxes p00 12, varying_boxes p01 / varying_locs p00, p01 16).
TEST(ReferenceVectors, Iros23MinBudgets) {
  for (const Vector& v : std::vector<Vector>{{"iros23/simple_problem.json", 12, 12},
                                             {"iros23/varying_boxes/p00.json", 12, 12},
                                             {"iros23/varying_boxes/p01.json", 24, 16},
                                             {"iros23/varying_locs/p00.json", 24, 16},
                                             {"iros23/varying_locs/p01.json", 24, 16},
                                             {"iros23/varying_budget/p00.json", 24, 16}})
    run_vector(v);
}

// Larger IROS'23 instances: varying_boxes p02 (layers 20 measured), p03/p04 (36 derived, not
// measured by the reference: confirmed for p03 by the explicit engine and the checker; p04,
// 16 s), varying_locs p02..p05 (24 derived). Release only.
#if !QUASAR_TEST_SANITIZED
TEST(ReferenceVectors, Iros23LargerInstances) {
  run_vector({"iros23/varying_boxes/p02.json", 24, 20}, quasar::io::Algorithm::dijkstra);
  run_vector({"iros23/varying_boxes/p02.json", 24, 20});
  run_vector({"iros23/varying_boxes/p03.json", 36, 19}, quasar::io::Algorithm::dijkstra);
  for (int i = 2; i <= 5; ++i)  // p06..p09 take 5-60 s each: benchmarks, not unit tests
    run_vector({"iros23/varying_locs/p0" + std::to_string(i) + ".json", 24, std::nullopt},
               quasar::io::Algorithm::dijkstra);
}
#endif

TEST(Pipeline, ReportsSizesTimesAndBoolVars) {
  Scenario sc = quasar::io::load_scenario(example("tests/games/minmax-2.json"));
  sc.explicit_store =
      quasar::settings::ExplicitStore::graph;  // the oracle: materialized game and product
  auto r = quasar::io::run_pipeline(sc);
  EXPECT_EQ(r->game->graph.num_states(), 107u);  // reachable game of §8.1 problem.pddl
  EXPECT_EQ(r->game->graph.num_edges(), 340u);   // the reference's ecount
  EXPECT_EQ(r->product->graph.num_states(), 107u * r->dfa.num_states());
  EXPECT_GT(r->bool_vars, 0u);
  std::vector<std::string> phases;
  for (const auto& [k, _] : r->times) phases.push_back(k);
  EXPECT_EQ(phases, (std::vector<std::string>{"translate", "dfa", "explore", "product", "solve",
                                              "verify"}));
  // The reachable product gives the same values (and here the same count).
  sc.product = quasar::settings::ProductDomain::reachable;
  auto r2 = quasar::io::run_pipeline(sc);
  EXPECT_EQ(r2->solution->initial_value(), 9);
  EXPECT_LT(r2->product->graph.num_states(), r->product->graph.num_states());
}

TEST(Pipeline, CompactStoreIsTheDefaultAndAgrees) {
  Scenario sc = quasar::io::load_scenario(example("tests/games/minmax-2.json"));
  RunOptions ro;
  ro.verify = false;
  ro.need_explicit_game = false;
  auto r = quasar::io::run_pipeline(sc, ro);
  ASSERT_TRUE(r->compact);
  EXPECT_FALSE(r->game);  // nothing else needs the materialized game
  EXPECT_FALSE(r->product);
  const quasar::synth::EngineStats st = r->solution->engine_stats();
  EXPECT_EQ(st.reachable_states.value(), 107u);
  EXPECT_EQ(st.game_edges.value(), 340u);
  EXPECT_EQ(st.product_states.value(), 107u * r->dfa.num_states());
  EXPECT_EQ(r->solution->initial_value(), 9);
  std::vector<std::string> phases;
  for (const auto& [k, _] : r->times) phases.push_back(k);
  EXPECT_EQ(phases, (std::vector<std::string>{"translate", "dfa", "explore (compact)", "solve"}));
  sc.explicit_store = quasar::settings::ExplicitStore::graph;
  auto g = quasar::io::run_pipeline(sc, ro);
  EXPECT_EQ(g->solution->iterations(), r->solution->iterations());
  // The two stores agree on the value and the optimal actions of every reachable product
  // state (not only on the initial value and the iteration count).
  ASSERT_TRUE(g->game && g->product);
  const auto& pg = *g->product;
  ASSERT_FALSE(pg.game_state.empty());
  std::size_t finite = 0;
  for (std::size_t p = 0; p < pg.game_state.size(); ++p) {
    const std::span<const std::uint32_t> state(
        g->game->state_values.data() + std::size_t(pg.game_state[p]) * g->game->num_vars,
        g->game->num_vars);
    const auto z = pg.dfa_state[p];
    const auto v = g->solution->value(state, z);
    EXPECT_EQ(r->solution->value(state, z), v) << "product state " << p;
    EXPECT_EQ(r->solution->optimal_ops(state, z), g->solution->optimal_ops(state, z)) << p;
    if (v != kInf) ++finite;
  }
  EXPECT_GT(finite, pg.game_state.size() / 2);  // a guard: not a comparison of infinities only
  // Dijkstra needs the graph store; symbolic engines have no explicit store.
  sc.explicit_store = quasar::settings::ExplicitStore::compact;
  sc.algorithm = quasar::io::Algorithm::dijkstra;
  EXPECT_THROW(quasar::io::run_pipeline(sc, ro), quasar::Error);
  sc.algorithm = quasar::io::Algorithm::vi;
  sc.engine = quasar::synth::Engine::symbolic;
  EXPECT_THROW(quasar::io::run_pipeline(sc, ro), quasar::Error);
}

TEST(Pipeline, MutatedStrategyIsRejected) {
  Scenario sc = quasar::io::load_scenario(example("tests/games/minmax-2.json"));
  RunOptions ro;
  ro.verify = false;
  auto r = quasar::io::run_pipeline(sc, ro);
  const quasar::synth::Solution& sol = *r->solution;
  const quasar::synth::CheckGame cg{*r->game, r->dfa_view};
  const auto init = std::span<const std::uint32_t>(r->game->state_values.data(), r->game->num_vars);
  const std::uint32_t z0 = r->dfa_view.initial;
  const auto opt = sol.optimal_ops(init, z0);
  ASSERT_FALSE(opt.empty());
  // Replace the initial action by another enabled one that is not optimal.
  const auto& g = r->game->graph;
  std::optional<std::uint32_t> bad;
  for (std::uint32_t c = g.choice_begin[g.initial]; c < g.choice_begin[g.initial + 1]; ++c)
    if (std::find(opt.begin(), opt.end(), g.choice_op[c]) == opt.end()) bad = g.choice_op[c];
  ASSERT_TRUE(bad.has_value());
  auto strat = [&](std::span<const std::uint32_t> s, std::uint32_t z) {
    if (z == z0 && std::equal(s.begin(), s.end(), init.begin()))
      return std::vector<std::uint32_t>{*bad};
    return sol.optimal_ops(s, z);
  };
  auto vals = [&](std::span<const std::uint32_t> s, std::uint32_t z) { return sol.value(s, z); };
  const auto res = quasar::synth::check_strategy(cg, Objective::minmax, 9, strat, vals);
  EXPECT_FALSE(res.ok);
  EXPECT_FALSE(res.message.empty());
  // The unmodified strategy passes.
  EXPECT_TRUE(quasar::synth::check_solution(cg, sol).ok);
}

TEST(Scenario, ParsesAndRejects) {
  const Scenario sc = quasar::io::parse_scenario(
      R"js({"domain": "d.pddl", "problem": "sub/p.pddl", "task": "F(a)", "objective": "coop",
          "aliases": {"a": "on(b0,l1)"}, "human_bound": 2, "turns": "alternating",
          "facts": ["top(l2)"], "expect": {"value": null}})js",
      "/x/y", "s.json");
  EXPECT_EQ(sc.domain, "/x/y/d.pddl");
  EXPECT_EQ(sc.problem, "/x/y/sub/p.pddl");
  EXPECT_EQ(sc.objective, Objective::coop);
  EXPECT_EQ(sc.aliases.at("a"), "on(b0,l1)");
  EXPECT_EQ(sc.human_bound, 2u);
  EXPECT_EQ(sc.facts, (std::vector<std::string>{"top(l2)"}));
  EXPECT_EQ(sc.expect_value, -1);
  auto fails = [](const std::string& text, const std::string& needle) {
    try {
      quasar::io::parse_scenario(text, "", "bad.json");
    } catch (const quasar::Error& e) {
      EXPECT_EQ(e.kind(), quasar::ErrorKind::input);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << text;
  };
  fails(R"js({"domain": "d", "problem": "p"})js", "missing \"task\"");
  fails(R"js({"domain": "d", "problem": "p", "task": "F a", "objective": "max"})js",
        "unknown objective");
  fails(R"js({"domain": "d", "problem": "p", "task": "F a", "colour": 1})js",
        "unknown scenario key");
  fails("{\"domain\": \"d\",\n \"problem\": }", "bad.json:2:");
  EXPECT_THROW(quasar::io::load_scenario("/nonexistent/s.json"), quasar::Error);
}

}  // namespace
