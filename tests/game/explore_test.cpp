// Exploration on hand-built tasks: the franka fixture (what domains/franka-hri.pddl
// translates to) against a direct implementation of the reference rules and against the
// reference's edge counts (REFERENCE-SEMANTICS.md §8).
#include <gtest/gtest.h>

#include <set>

#include "common/error.hpp"
#include "franka_fixture.hpp"
#include "game/explicit_game.hpp"

namespace quasar::game {
namespace {

using testing::FrankaProblem;

ExplicitGame explore_fixture(const FrankaProblem& p, TurnModel turns = TurnModel::reactive,
                             std::optional<std::uint32_t> bound = {}, std::int64_t f = 1) {
  ArenaOptions opt;
  opt.turns = turns;
  opt.human_bound = bound;
  return explore(make_arena(testing::franka_task(p, f, turns == TurnModel::alternating), opt));
}

struct Case {
  const char* name;
  FrankaProblem problem;
  std::uint64_t states;  // 0 = not known from the reference
  std::uint64_t edges;
};

TEST(ExploreFixture, ReactiveMatchesReferenceRulesAndCounts) {
  const std::vector<Case> cases = {
      {"quantitative problem", testing::quantitative_problem(), 0, 340},
      {"arch1", testing::arch1_problem(), 0, 4884},
      {"arch2", testing::arch2_problem(), 0, 10188},
      {"regret problem", testing::regret_problem(), 0, 898},
      {"regret problem_1", testing::regret_problem_1(), 0, 276},
      {"iros varying_boxes p00", testing::iros_boxes_p00(), 465, 4232},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto ref = testing::reference_counts(c.problem);
    EXPECT_EQ(ref.edges, c.edges);
    if (c.states) {
      EXPECT_EQ(ref.states, c.states);
    }
    ExplicitGame g = explore_fixture(c.problem);
    EXPECT_EQ(g.graph.num_states(), ref.states);
    EXPECT_EQ(g.graph.num_edges(), ref.edges);
  }
}

TEST(ExploreFixture, AlternatingBoundedMatchesReference) {
  const std::vector<Case> cases = {
      {"bounded problem", testing::bounded_problem(), 0, 2113},
      {"bounded arch", testing::bounded_arch_problem(), 0, 28701},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    auto ref = testing::reference_counts(c.problem, 3);
    EXPECT_EQ(ref.edges, c.edges);
    ExplicitGame g = explore_fixture(c.problem, TurnModel::alternating, 3);
    EXPECT_EQ(g.graph.num_states(), ref.states);
    EXPECT_EQ(reference_edges(g.graph, TurnModel::alternating), ref.edges);
    EXPECT_EQ(g.num_vars, 1u + c.problem.box_init.size() + 1u);
  }
}

// Structural invariants of the CSR graph: the pass response first, targets in range,
// choices in ascending operator order, state 0 = the initial state.
TEST(ExploreFixture, GraphShape) {
  FrankaProblem p = testing::quantitative_problem();
  Arena arena = make_arena(testing::franka_task(p, 3));
  ExplicitGame g = explore(arena);
  const GameGraph& gg = g.graph;
  ASSERT_EQ(gg.initial, 0u);
  ASSERT_EQ(gg.choice_begin.size(), gg.num_states() + 1);
  ASSERT_EQ(gg.resp_begin.size(), gg.num_choices() + 1);
  std::vector<std::uint32_t> init(g.state_values.begin(), g.state_values.begin() + g.num_vars);
  EXPECT_EQ(init, arena.initial_state());
  std::set<std::vector<std::uint32_t>> distinct;
  for (std::uint32_t s = 0; s < gg.num_states(); ++s) {
    distinct.insert(std::vector<std::uint32_t>(g.state_values.begin() + s * g.num_vars,
                                               g.state_values.begin() + (s + 1) * g.num_vars));
    for (std::uint32_t c = gg.choice_begin[s]; c < gg.choice_begin[s + 1]; ++c) {
      if (c > gg.choice_begin[s]) {
        EXPECT_LT(gg.choice_op[c - 1], gg.choice_op[c]);
      }
      EXPECT_EQ(gg.choice_cost[c], arena.task.operators[gg.choice_op[c]].cost);
      ASSERT_LT(gg.resp_begin[c], gg.resp_begin[c + 1]);
      EXPECT_EQ(gg.resp_op[gg.resp_begin[c]], kNoMove);
      for (std::uint32_t r = gg.resp_begin[c]; r < gg.resp_begin[c + 1]; ++r) {
        EXPECT_LT(gg.resp_target[r], gg.num_states());
        if (r > gg.resp_begin[c]) {
          EXPECT_EQ(arena.task.operators[gg.resp_op[r]].name, "human-move");
        }
      }
    }
  }
  EXPECT_EQ(distinct.size(), gg.num_states());
}

TEST(ExploreFixture, SequentialAndBoundedReactive) {
  FrankaProblem p = testing::quantitative_problem();
  ExplicitGame reactive = explore_fixture(p);
  ExplicitGame sequential = explore_fixture(p, TurnModel::sequential);
  // In the sequential model the human may also move into a spot the robot just vacated by
  // grasping, and (with this domain) may move the box being grasped... no: a grasped box is
  // at ee in t. Sequential is never more restrictive than reactive on this domain.
  EXPECT_GE(sequential.graph.num_edges(), reactive.graph.num_edges());
  // A bound K = 0 removes every human move: edges = choices.
  ExplicitGame k0 = explore_fixture(p, TurnModel::reactive, 0);
  EXPECT_EQ(k0.graph.num_edges(), k0.graph.num_choices());
  // Bounded reactive game: every human response decrements the counter.
  ExplicitGame k2 = explore_fixture(p, TurnModel::reactive, 2);
  const GameGraph& g = k2.graph;
  const std::uint32_t kv = k2.num_vars - 1;
  for (std::uint32_t s = 0; s < g.num_states(); ++s)
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
      for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
        std::uint32_t k = k2.state_values[s * k2.num_vars + kv];
        std::uint32_t k_next = k2.state_values[g.resp_target[r] * k2.num_vars + kv];
        EXPECT_EQ(k_next, g.resp_op[r] == kNoMove ? k : k - 1);
      }
}

TEST(Arena, HumanRuleAndOptions) {
  pddl::Task t = testing::franka_task(testing::quantitative_problem(), 3);
  Arena a = make_arena(t);
  std::size_t humans = 0;
  for (const auto& op : t.operators) humans += op.name == "human-move";
  EXPECT_EQ(a.human_ops.size(), humans);
  EXPECT_EQ(a.robot_ops.size() + a.human_ops.size(), t.operators.size());
  ArenaOptions o;
  o.human.prefixes = {};
  o.human.names = {"HUMAN-MOVE", "release"};
  Arena b = make_arena(t, o);
  EXPECT_GT(b.human_ops.size(), humans);
  o.human.prefixes = {""};  // everything is the human's
  EXPECT_THROW(make_arena(t, o), Error);
  ArenaOptions alt;
  alt.turns = TurnModel::alternating;
  EXPECT_THROW(make_arena(t, alt), Error);
  ArenaOptions unit;
  unit.unit_costs = true;
  for (const auto& op : make_arena(t, unit).task.operators) EXPECT_EQ(op.cost, 1);
  EXPECT_EQ(parse_turn_model("Sequential"), TurnModel::sequential);
  EXPECT_THROW(parse_turn_model("simultaneous"), Error);
}

TEST(ExploreFixture, LimitsAreEnforced) {
  Arena a = make_arena(testing::franka_task(testing::arch1_problem(), 1));
  ExploreOptions o;
  o.max_states = 10;
  try {
    explore(a, o);
    FAIL() << "no limit error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::memory_limit);
  }
  ExploreOptions d;
  d.deadline = Deadline::after_seconds(-1);
  try {
    explore(a, d);
    FAIL() << "no deadline error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::time_limit);
  }
}

}  // namespace
}  // namespace quasar::game
