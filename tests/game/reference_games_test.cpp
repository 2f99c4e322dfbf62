// domains/franka-hri.pddl (+ the alternating variant) on the reference's unmodified
// problem files: the reference's reachable states and edge counts (REFERENCE-SEMANTICS.md
// §8), ground operator costs (§3 with the else quirks of §9.6), and agreement with the
// hand-built fixture task.
#include <gtest/gtest.h>

#include <map>

#include "common/error.hpp"
#include "franka_fixture.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"
#include "tests/common/workload.hpp"

namespace quasar::game {
namespace {

const std::string kShared = QUASAR_SHARED_DIR;
const std::string kPddl = kShared + "/reference/pddl/";
const std::string kDomain = std::string(QUASAR_SOURCE_DIR) + "/domains/franka-hri.pddl";
const std::string kAltDomain =
    std::string(QUASAR_SOURCE_DIR) + "/domains/franka-hri-alternating.pddl";
const std::vector<std::string> kArchFacts = {"support(l0)", "support(l1)", "top(l2)"};

struct Vector {
  const char* problem;
  std::uint64_t states;  // 0 = the reference does not report it
  std::uint64_t edges;
  bool arch = false;
};

ExplicitGame explore_file(const std::string& domain, const std::string& problem,
                          const LoadOptions& o) {
  return explore(load_arena(domain, problem, o));
}

TEST(ReferenceGames, ReactiveEdgeCounts) {
  const std::vector<Vector> vectors = {
      {"tests/test_quantitative_games/problem.pddl", 0, 340},
      {"tests/test_qualitative_games/problem.pddl", 0, 340},
      {"tests/test_quantitative_games/problem_arch1.pddl", 0, 4884, true},
      {"tests/test_quantitative_games/problem_arch2.pddl", 0, 10188, true},
      {"tests/test_qualitative_games/problem_arch1.pddl", 0, 4884, true},
      {"tests/test_regret_synthesis/problem.pddl", 0, 898},
      {"tests/test_regret_synthesis/problem_1.pddl", 0, 276},
      {"iros23/simple_problem.pddl", 85, 276},
      {"iros23/varying_boxes/p00.pddl", 465, 4232},
      {"iros23/varying_boxes/p01.pddl", 3937, 51348},
      {"iros23/varying_locs/p00.pddl", 2287, 18171},
      {"iros23/varying_locs/p01.pddl", 3937, 51348},
      {"iros23/varying_budget/p00.pddl", 2287, 18171},
      // quasar's own numbers (§8.3 did not measure p02): re-derived by the hand-built
      // fixture (VaryingLocsP02FixtureRederived) and the symbolic engine
      // (tests/io/goldens_test.cpp).
      {"iros23/varying_locs/p02.pddl", 6337, 123207},
  };
  for (const auto& v : vectors) {
    SCOPED_TRACE(v.problem);
    LoadOptions o;
    if (v.arch) o.facts = kArchFacts;
    ExplicitGame g = explore_file(kDomain, kPddl + v.problem, o);
    if (v.states) {
      EXPECT_EQ(g.graph.num_states(), v.states);
    }
    EXPECT_EQ(g.graph.num_edges(), v.edges);
  }
}

#if !QUASAR_TEST_SANITIZED
TEST(ReferenceGames, VaryingBoxesP02) {  // the largest reference vector (~0.4 M edges)
  ExplicitGame g = explore_file(kDomain, kPddl + "iros23/varying_boxes/p02.pddl", {});
  EXPECT_EQ(g.graph.num_states(), 25441u);
  EXPECT_EQ(g.graph.num_edges(), 385556u);
}
#endif

TEST(ReferenceGames, AlternatingBoundedEdgeCounts) {
  const std::vector<Vector> vectors = {
      {"tests/test_bnd_human_games/problem.pddl", 0, 2113},
      {"tests/test_bnd_human_games/problem_arch.pddl", 0, 28701, true},
  };
  for (const auto& v : vectors) {
    SCOPED_TRACE(v.problem);
    LoadOptions o;
    if (v.arch) o.facts = kArchFacts;
    o.arena.turns = TurnModel::alternating;
    o.arena.human_bound = 3;
    Arena a = load_arena(kAltDomain, kPddl + v.problem, o);
    ExplicitGame g = explore(a);
    EXPECT_EQ(reference_edges(g.graph, TurnModel::alternating), v.edges);
    EXPECT_EQ(g.num_vars, a.task.variables.size() + 1);
  }
}

// varying_locs/p02's sizes above are quasar's own: the hand-built fixture task (§2's rules
// written in tests/game/franka_fixture.hpp, not translated from PDDL) explores to the same
// 6,337 states and 123,207 edges.
TEST(ReferenceGames, VaryingLocsP02FixtureRederived) {
  const testing::FrankaProblem p02{{"l0", "l1", "l2", "l3"},
                                   {"l6", "l7", "l8", "l9", "l10"},
                                   "else",
                                   {"l0", "l6", "l1"},
                                   {},
                                   {}};
  const ExplicitGame g = explore(make_arena(testing::franka_task(p02, 3), {}));
  EXPECT_EQ(g.graph.num_states(), 6337u);
  EXPECT_EQ(g.graph.num_edges(), 123207u);
}

// The translated domain and the hand-built fixture define the same game: same reachable
// states (as sets of true atoms) and edges, under every turn model.
TEST(ReferenceGames, TranslatedDomainEqualsFixture) {
  struct Pair {
    const char* problem;
    testing::FrankaProblem fixture;
    bool arch;
  };
  const std::vector<Pair> pairs = {
      {"tests/test_quantitative_games/problem.pddl", testing::quantitative_problem(), false},
      {"tests/test_quantitative_games/problem_arch2.pddl", testing::arch2_problem(), true},
      {"tests/test_regret_synthesis/problem.pddl", testing::regret_problem(), false},
  };
  for (const auto& p : pairs)
    for (TurnModel turns : {TurnModel::reactive, TurnModel::sequential}) {
      SCOPED_TRACE(std::string(p.problem) + " " + turn_model_name(turns));
      LoadOptions o;
      if (p.arch) o.facts = kArchFacts;
      o.arena.turns = turns;
      o.arena.human_bound = 2;
      Arena a = load_arena(kDomain, kPddl + p.problem, o);
      ExplicitGame g = explore(a);
      ArenaOptions fo;
      fo.turns = turns;
      fo.human_bound = 2;
      Arena fa = make_arena(testing::franka_task(p.fixture, 3), fo);
      ExplicitGame fg = explore(fa);
      EXPECT_EQ(g.graph.num_states(), fg.graph.num_states());
      EXPECT_EQ(g.graph.num_edges(), fg.graph.num_edges());
      EXPECT_EQ(g.graph.num_choices(), fg.graph.num_choices());
    }
}

// §3 costs of specific ground operators, f = 3 and f = 1, including the else quirks.
TEST(ReferenceGames, OperatorCosts) {
  // problem_1 of the regret tests: box_loc l0 l1, hbox_loc l6 l7, b0@l0, b1@l6, ready else.
  const std::string problem = kPddl + "tests/test_regret_synthesis/problem_1.pddl";
  for (double f : {3.0, 2.0, 1.0}) {
    SCOPED_TRACE(f);
    LoadOptions o;
    o.weight = f;
    o.translate.reachability_pruning = false;  // keep every operator, to price them all
    pddl::Task t = load_task(kDomain, problem, o);
    std::map<std::string, std::int64_t> cost;
    for (const auto& op : t.operators) cost[operator_name(op)] = op.cost;
    const std::int64_t F = static_cast<std::int64_t>(f);
    const std::map<std::string, std::int64_t> expected = {
        {"transit(b0,l0,l1)", F},      // destination (box location) in R
        {"transit(b0,l6,l7)", 1},      // destination in H
        {"transit(b0,l6,l1)", F},      // from H to R: the destination decides
        {"transit(b0,else,l0)", F},    // from the home pose: the destination
        {"transit(b0,else,l6)", 1},    //
        {"transit(b0,l0,else)", F},    // box at else: priced by the source (quirk)
        {"transit(b0,l6,else)", 1},    //
        {"transit(b0,else,else)", 1},  // both else: 1
        {"grasp(b1,l0)", F},           //
        {"grasp(b1,l7)", 1},           //
        {"grasp(b1,else)", 1},         // grasp at else: 1
        {"transfer(b0,l0,l6)", 1},     // by the destination
        {"transfer(b0,l6,l1)", F},     //
        {"transfer(b0,else,l1)", F},   //
        {"transfer(b0,else,l7)", 1},   //
        {"release(b1,l1)", F},         //
        {"release(b1,l6)", 1},         //
        {"human-move(b0,l6,l7)", 0},   // human actions are free
    };
    for (const auto& [name, c] : expected) {
      ASSERT_TRUE(cost.count(name)) << name;
      EXPECT_EQ(cost[name], c) << name;
    }
    // §1.2: the reference's counts (no-op transfer/human-move dropped by l1 != l2).
    std::map<std::string, int> count;
    for (const auto& op : t.operators) ++count[op.name];
    EXPECT_EQ(count["transit"], 50);
    EXPECT_EQ(count["grasp"], 10);
    EXPECT_EQ(count["transfer"], 32);
    EXPECT_EQ(count["release"], 8);
    EXPECT_EQ(count["human-move"], 4);
  }
}

TEST(ReferenceGames, WeightDefaultAndErrors) {
  const std::string problem = kPddl + "tests/test_regret_synthesis/problem_1.pddl";
  Arena a = load_arena(kDomain, problem);  // default f = 3
  std::int64_t max_cost = 0;
  for (auto op : a.robot_ops) max_cost = std::max(max_cost, a.cost(op));
  EXPECT_EQ(max_cost, 3);
  // The reference's own domain has no (weight): --weight is an error there.
  LoadOptions o;
  o.weight = 2;
  try {
    load_arena(kPddl + "iros23/domain.pddl", problem, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
  }
  // ... and without it every operator costs 1 there (no :action-costs).
  Arena r = load_arena(kPddl + "iros23/domain.pddl", problem);
  for (auto op : r.robot_ops) EXPECT_EQ(r.cost(op), 1);
  o.weight = 2.5;
  EXPECT_THROW(load_arena(kDomain, problem, o), Error);
  try {
    load_arena(kDomain, kPddl + "no/such/problem.pddl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
  }
  LoadOptions bad;
  bad.facts = {"top(l99)"};
  try {
    load_arena(kDomain, problem, bad);
    FAIL();
  } catch (const Error& e) {
    // A fact is an option value: usage, naming the fact and the unknown object.
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_NE(std::string(e.what()).find("fact 'top(l99)': undefined object 'l99'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(pddl::parse_fact("Top(l2)").str(), "top(l2)");
  EXPECT_EQ(pddl::parse_fact(" (on  b0 l1) ").str(), "on(b0,l1)");
  EXPECT_EQ(pddl::parse_fact("on(b0, l1)").str(), "on(b0,l1)");
  EXPECT_THROW(pddl::parse_fact("on(b0"), Error);
}

// The reference's own (unannotated) domain under the reactive model is a different game
// (no destination-free checks, no protected box): the extra preconditions matter.
TEST(ReferenceGames, ReferenceDomainAloneDiffers) {
  const std::string problem = kPddl + "tests/test_quantitative_games/problem.pddl";
  ExplicitGame g =
      explore(load_arena(kPddl + "tests/test_quantitative_games/domain.pddl", problem));
  EXPECT_NE(g.graph.num_edges(), 340u);
}

}  // namespace
}  // namespace quasar::game
