// REFERENCE-SEMANTICS.md §8.2 regret vectors on every explicit regret engine: min budget,
// B, G^u / G^br counts and leaf sets, fixed-point layers, cooperative optimum, regret value,
// iteration counts and the robot's optimal first actions.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "regret_test_util.hpp"

namespace quasar::synth::regtest {
namespace {

using dd::kInf;
using dd::Value;

std::vector<Value> range(Value lo, Value hi) {
  std::vector<Value> v(std::size_t(hi - lo + 1));
  std::iota(v.begin(), v.end(), lo);
  return v;
}

struct Vector {
  game::testing::FrankaProblem problem;
  std::int64_t f;
  std::string formula;
  Value min_budget, budget;
  RegretGraphCounts gu, gbr;
  std::vector<Value> ba_set;
  Value regret;
  std::uint32_t minmax_iters, coop_iters, regret_iters;
};

void check_counts(const RegretGraphCounts& got, const RegretGraphCounts& want) {
  EXPECT_EQ(got.states, want.states);
  EXPECT_EQ(got.leaves, want.leaves);
  EXPECT_EQ(got.edges, want.edges);
  EXPECT_EQ(got.leaf_values, want.leaf_values);
  EXPECT_EQ(got.fp_layer, want.fp_layer);
}

/// The min-max value iteration of REFERENCE-SEMANTICS.md §5.1, written here from its
/// definition (synchronous, W_0 = 0 on accepting states and ∞ elsewhere, stop at the first k
/// with W_k = W_{k-1}) on the product graph, independently of the engines: (k, W_k(initial)).
std::pair<std::uint32_t, Value> jacobi_minmax(const game::ProductGame& pg) {
  const game::GameGraph& g = pg.graph;
  std::vector<Value> w(g.num_states(), kInf);
  for (std::uint32_t p = 0; p < g.num_states(); ++p)
    if (pg.accepting[p]) w[p] = 0;
  for (std::uint32_t k = 1;; ++k) {
    std::vector<Value> next = w;
    for (std::uint32_t p = 0; p < g.num_states(); ++p) {
      if (pg.accepting[p]) continue;
      for (std::uint32_t c = g.choice_begin[p]; c < g.choice_begin[p + 1]; ++c) {
        Value worst = 0;
        for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
          worst = std::max(worst, w[g.resp_target[r]]);
        if (worst != kInf) next[p] = std::min(next[p], g.choice_cost[c] + worst);
      }
    }
    if (next == w) return {k, w[g.initial]};
    w = std::move(next);
  }
}

void run_vector(const Vector& v, RegretAlgorithm alg) {
  auto s = franka_case(v.problem, v.f, v.formula);
  RegretOptions o;
  o.algorithm = alg;
  o.count_graphs = true;
  auto sol = alg == RegretAlgorithm::reference ? solve_regret_explicit(input_of(*s), o)
                                               : solve_regret_fast(input_of(*s), o);
  const RegretReport& r = sol->report();
  EXPECT_EQ(r.min_budget, v.min_budget);
  EXPECT_EQ(r.budget, v.budget);
  EXPECT_EQ(r.coop_value, 1);
  EXPECT_EQ(r.regret, v.regret);
  ASSERT_TRUE(r.graph_of_utility && r.graph_of_best_response);
  {
    SCOPED_TRACE("graph of utility");
    check_counts(*r.graph_of_utility, v.gu);
  }
  {
    SCOPED_TRACE("graph of best response");
    check_counts(*r.graph_of_best_response, v.gbr);
  }
  ASSERT_TRUE(r.best_alternatives);
  EXPECT_EQ(*r.best_alternatives, v.ba_set);
  if (alg == RegretAlgorithm::reference) {
    // §8.2 states no min-max layer count for these problems: the §5.1 iteration written
    // above gives it (and gives the reference's 12 on the §8.3 instances, IrosIterations).
    const auto [k, value] = jacobi_minmax(*s->product);
    EXPECT_EQ(value, v.min_budget);
    EXPECT_EQ(k, v.minmax_iters);
    EXPECT_EQ(r.iterations.minmax, v.minmax_iters);
    EXPECT_EQ(r.iterations.coop, v.coop_iters);
    EXPECT_EQ(r.iterations.regret, v.regret_iters);
  }
  const auto init = initial_state(*s);
  EXPECT_EQ(sol->value(init, s->view.initial, 0, kInf), v.regret);
}

const game::testing::FrankaProblem kProblem = game::testing::regret_problem();
const game::testing::FrankaProblem kProblem1 = game::testing::regret_problem_1();
const std::string kFormula = "F(p01) | F(p17)";

Vector f2() {
  return {kProblem,
          2,
          kFormula,
          8,
          10,
          {284, 105, 1445, range(1, 10), 12},
          {438, 168, 2223, range(0, 9), 12},
          range(1, 10),
          7,
          8,
          4,
          5};
}
Vector f3() {
  return {kProblem,
          3,
          kFormula,
          12,
          15,
          {483, 167, 2623, range(1, 15), 18},
          {1028, 368, 5625, range(0, 14), 18},
          range(1, 15),
          11,
          8,
          4,
          5};
}
Vector issue3() {
  return {kProblem1, 3, kFormula, 4, 5, {12, 4, 30, {1, 3, 4}, 8}, {12, 4, 30, {0, 1, 2}, 8},
          {1, 3, 4}, 1, 8,        4, 5};
}

class RegretVectors : public ::testing::TestWithParam<RegretAlgorithm> {};

TEST_P(RegretVectors, F2) {
  run_vector(f2(), GetParam());
}
TEST_P(RegretVectors, F3) {
  run_vector(f3(), GetParam());
}
TEST_P(RegretVectors, Issue3) {
  run_vector(issue3(), GetParam());
}

// §8.3 "fixed-point layer counts (min-max game; cooperative game on G^u; regret game on
// G^br)" of simple_problem (= problem_1 with F(p01)) and varying_boxes/p00, f = 3: 12; 7
// (hybrid, the explicit engine's definition); 7. The §5.1 iteration above gives 12 as well.
TEST(RegretIterations, IrosIterations) {
  for (const auto& problem : {game::testing::regret_problem_1(), game::testing::iros_boxes_p00()}) {
    auto s = franka_case(problem, 3, "F(p01)");
    SCOPED_TRACE(s->game->graph.num_states());
    RegretOptions o;
    o.algorithm = RegretAlgorithm::reference;
    const RegretReport r = solve_regret_explicit(input_of(*s), o)->report();
    EXPECT_EQ(r.min_budget, 12);
    EXPECT_EQ(r.iterations.minmax, 12u);
    EXPECT_EQ(r.iterations.coop, 7u);
    EXPECT_EQ(r.iterations.regret, 7u);
    EXPECT_EQ(jacobi_minmax(*s->product), (std::pair<std::uint32_t, Value>{12, 12}));
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, RegretVectors,
                         ::testing::Values(RegretAlgorithm::reference, RegretAlgorithm::fast),
                         [](const auto& test_info) {
                           return test_info.param == RegretAlgorithm::reference ? "explicit"
                                                                                : "fast";
                         });

}  // namespace
}  // namespace quasar::synth::regtest

namespace quasar::synth::regtest {
namespace {

bool has_prefix(const std::vector<std::string>& names, const std::string& prefix) {
  for (const auto& n : names)
    if (n.rfind(prefix, 0) == 0) return true;
  return false;
}

std::unique_ptr<RegretSolution> solve(const GameCase& s, RegretAlgorithm alg) {
  RegretOptions o;
  o.algorithm = alg;
  return alg == RegretAlgorithm::reference ? solve_regret_explicit(input_of(s), o)
                                           : solve_regret_fast(input_of(s), o);
}

class RegretFirstActions : public ::testing::TestWithParam<RegretAlgorithm> {};

// f = 2 and f = 3: the robot's optimal first actions are {transit b0, transit b1} (§8.2,
// measured; the tests assert ∋ transit b1).
TEST_P(RegretFirstActions, ProblemTie) {
  for (std::int64_t f : {2, 3}) {
    auto s = franka_case(game::testing::regret_problem(), f, "F(p01) | F(p17)");
    auto sol = solve(*s, GetParam());
    const auto names = op_names(*s, sol->optimal_ops(initial_state(*s), s->view.initial, 0, kInf));
    ASSERT_EQ(names.size(), 2u) << f;
    EXPECT_TRUE(has_prefix(names, "transit(b0")) << f;
    EXPECT_TRUE(has_prefix(names, "transit(b1")) << f;
  }
}

// f = 3: after transit b1 answered by human-move b1 l6 -> l8, transit b1 is optimal again.
TEST_P(RegretFirstActions, TwoChanceSecondStep) {
  auto s = franka_case(game::testing::regret_problem(), 3, "F(p01) | F(p17)");
  auto sol = solve(*s, GetParam());
  const game::GameGraph& g = s->game->graph;
  const auto init = initial_state(*s);
  bool found = false;
  for (std::uint32_t c = g.choice_begin[g.initial]; c < g.choice_begin[g.initial + 1]; ++c) {
    const std::string rn = game::operator_name(s->arena.task.operators[g.choice_op[c]]);
    if (rn.rfind("transit(b1", 0) != 0) continue;
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
      if (g.resp_op[r] == game::kNoMove) continue;
      const std::string hn = game::operator_name(s->arena.task.operators[g.resp_op[r]]);
      if (hn != "human-move(b1,l6,l8)") continue;
      found = true;
      const std::uint32_t t = g.resp_target[r];
      const auto label = game::label_of(*s->game, t, s->view.props);
      std::vector<char> lab(label.begin(), label.end());
      const std::unique_ptr<bool[]> lb(new bool[lab.size() + 1]);
      for (std::size_t i = 0; i < lab.size(); ++i) lb[i] = lab[i] != 0;
      const std::uint32_t z = s->view.step(s->view.initial, {lb.get(), lab.size()});
      const Value u = g.choice_cost[c];
      const Value b = sol->best_alternative(init, s->view.initial, 0, g.choice_op[c]);
      const auto names = op_names(*s, sol->optimal_ops(symtest::state_of(*s->game, t), z, u, b));
      EXPECT_TRUE(has_prefix(names, "transit(b1")) << ::testing::PrintToString(names);
    }
  }
  EXPECT_TRUE(found);
}

// problem_1: transit b1 is the unique optimal first action (regret 1).
TEST_P(RegretFirstActions, Issue3Unique) {
  auto s = franka_case(game::testing::regret_problem_1(), 3, "F(p01) | F(p17)");
  auto sol = solve(*s, GetParam());
  const auto names = op_names(*s, sol->optimal_ops(initial_state(*s), s->view.initial, 0, kInf));
  ASSERT_EQ(names.size(), 1u);
  EXPECT_TRUE(has_prefix(names, "transit(b1"));
}

// problem_1, F(p00) (b0 already at l0; the initial label is not read): min budget 1, B 2,
// regret 0, first action transit b1 (§8.2 additional vector).
TEST_P(RegretFirstActions, InitialLabelNotRead) {
  auto s = franka_case(game::testing::regret_problem_1(), 3, "F(p00)");
  auto sol = solve(*s, GetParam());
  EXPECT_EQ(sol->report().min_budget, 1);
  EXPECT_EQ(sol->report().budget, 2);
  EXPECT_EQ(sol->report().regret, 0);
  const auto names = op_names(*s, sol->optimal_ops(initial_state(*s), s->view.initial, 0, kInf));
  EXPECT_TRUE(has_prefix(names, "transit(b1")) << ::testing::PrintToString(names);
}

INSTANTIATE_TEST_SUITE_P(Engines, RegretFirstActions,
                         ::testing::Values(RegretAlgorithm::reference, RegretAlgorithm::fast),
                         [](const auto& test_info) {
                           return test_info.param == RegretAlgorithm::reference ? "explicit"
                                                                                : "fast";
                         });

}  // namespace
}  // namespace quasar::synth::regtest
