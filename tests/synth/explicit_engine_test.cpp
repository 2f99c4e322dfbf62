// Explicit engines on hand-built product games: values, iteration counts (§5.1 indexing),
// optimal operators and tie-break, qualitative stop layers, Dijkstra agreement.
#include <gtest/gtest.h>

#include <random>

#include "graph_builder.hpp"
#include "synth/explicit.hpp"

namespace {

using quasar::dd::kInf;
using quasar::game::ProductGame;
using quasar::synth::ExplicitAlgorithm;
using quasar::synth::ExplicitOptions;
using quasar::synth::Objective;
using quasar::synth::solve_product;

using quasar::synth::testing::ChoiceSpec;

ProductGame make_game(const std::vector<std::vector<ChoiceSpec>>& states,
                      const std::vector<std::uint32_t>& accepting, std::uint32_t initial = 0) {
  ProductGame pg;
  auto& g = pg.graph;
  g.initial = initial;
  quasar::synth::testing::build_graph(states, g);
  const auto n = std::uint32_t(states.size());
  pg.accepting.assign(n, 0);
  for (auto a : accepting) pg.accepting[a] = 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    pg.game_state.push_back(i);
    pg.dfa_state.push_back(0);
  }
  return pg;
}

// s0: op5 (1) -> {1,2}, op2 (3) -> {3};  s1: op0 (1) -> {3};  s2: op0 (2) -> {3}, op1 (1) -> {2}.
ProductGame diamond() {
  return make_game({{{5, 1, {1, 2}}, {2, 3, {3}}}, {{0, 1, {3}}}, {{0, 2, {3}}, {1, 1, {2}}}, {}},
                   {3});
}

std::vector<std::uint32_t> opt_ops(const ProductGame& pg, const quasar::synth::ProductValues& v,
                                   std::uint32_t p) {
  std::vector<std::uint32_t> ops;
  for (auto i = v.opt_begin[p]; i < v.opt_begin[p + 1]; ++i)
    ops.push_back(pg.graph.choice_op[v.opt_choice[i]]);
  return ops;
}

TEST(ExplicitEngine, MinMaxValuesIterationsAndTies) {
  const ProductGame pg = diamond();
  const auto v = solve_product(pg, Objective::minmax);
  EXPECT_EQ(v.value, (std::vector<quasar::dd::Value>{3, 1, 2, 0}));
  EXPECT_EQ(v.iterations, 2u);                                       // W_1 already final, W_2 = W_1
  EXPECT_EQ(opt_ops(pg, v, 0), (std::vector<std::uint32_t>{2, 5}));  // both optimal, ascending
  EXPECT_EQ(opt_ops(pg, v, 2), (std::vector<std::uint32_t>{0}));     // the self-loop is not
  EXPECT_TRUE(opt_ops(pg, v, 3).empty());
}

TEST(ExplicitEngine, CooperativeValuesAndIterations) {
  const ProductGame pg = diamond();
  const auto v = solve_product(pg, Objective::coop);
  EXPECT_EQ(v.value, (std::vector<quasar::dd::Value>{2, 1, 2, 0}));
  EXPECT_EQ(v.iterations, 3u);
  EXPECT_EQ(opt_ops(pg, v, 0), (std::vector<std::uint32_t>{5}));
}

TEST(ExplicitEngine, QualitativeStopsWhenInitialWins) {
  // Chain 0 -> 1 -> 2 -> 3(acc); plus 4 -> 4 (losing) and 5 -> {3}: initial wins at layer 3.
  const ProductGame pg = make_game(
      {{{0, 1, {1}}}, {{0, 1, {2}}}, {{0, 1, {3}}}, {}, {{0, 1, {4}}}, {{0, 1, {3}}}}, {3});
  const auto v = solve_product(pg, Objective::qual);
  EXPECT_EQ(v.iterations, 3u);
  EXPECT_EQ(v.value[0], 0);
  EXPECT_EQ(v.value[4], kInf);
  // Losing initial state: stops at the first j with Win_j = Win_{j-1}.
  const ProductGame lose = make_game({{{0, 1, {0, 1}}}, {}, {{0, 1, {1}}}, {{0, 1, {2}}}}, {1});
  const auto l = solve_product(lose, Objective::qual);
  EXPECT_EQ(l.value[0], kInf);
  EXPECT_EQ(l.value[3], 0);
  EXPECT_EQ(l.iterations, 3u);  // Win_1 = {1,2}, Win_2 = {1,2,3}, Win_3 = Win_2
  const auto lm = solve_product(lose, Objective::minmax);
  EXPECT_EQ(lm.value[0], kInf);
  EXPECT_EQ(lm.value[3], 2);
  const auto lc = solve_product(lose, Objective::coop);
  EXPECT_EQ(lc.value[0], 1);
}

TEST(ExplicitEngine, NoAcceptingStateCountsZeroIterations) {
  const ProductGame pg = make_game({{{0, 1, {0}}}}, {});
  for (auto obj : {Objective::minmax, Objective::coop, Objective::qual}) {
    const auto v = solve_product(pg, obj);
    EXPECT_EQ(v.iterations, 0u);
    EXPECT_EQ(v.value[0], kInf);
  }
}

TEST(ExplicitEngine, ZeroCostChoicesDoNotCycle) {
  // s0: op0 (0) -> {0} self-loop, op1 (0) -> {1}; s1 accepting.  Value 0 either way, but only
  // op1 makes progress.
  const ProductGame pg = make_game({{{0, 0, {0}}, {1, 0, {1}}}, {}}, {1});
  for (auto alg : {ExplicitAlgorithm::value_iteration, ExplicitAlgorithm::dijkstra}) {
    ExplicitOptions o;
    o.algorithm = alg;
    const auto v = solve_product(pg, Objective::minmax, o);
    EXPECT_EQ(v.value[0], 0);
    EXPECT_EQ(opt_ops(pg, v, 0), (std::vector<std::uint32_t>{1}));
  }
}

TEST(ExplicitEngine, DijkstraAgreesWithValueIterationOnRandomGames) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 300; ++round) {
    const std::uint32_t n = 2 + rng() % 25;
    std::vector<std::vector<ChoiceSpec>> states(n);
    std::vector<std::uint32_t> acc;
    for (std::uint32_t s = 0; s < n; ++s) {
      if (rng() % 5 == 0) {
        acc.push_back(s);
        continue;
      }
      const int nc = rng() % 4;
      for (int c = 0; c < nc; ++c) {
        ChoiceSpec cs{std::uint32_t(rng() % 6), std::int64_t(1 + rng() % 3), {}};
        const int nr = 1 + rng() % 3;
        for (int r = 0; r < nr; ++r) cs.targets.push_back(rng() % n);
        states[s].push_back(cs);
      }
    }
    const ProductGame pg = make_game(states, acc);
    for (auto obj : {Objective::minmax, Objective::coop}) {
      ExplicitOptions d;
      d.algorithm = ExplicitAlgorithm::dijkstra;
      const auto vi = solve_product(pg, obj);
      const auto dj = solve_product(pg, obj, d);
      ASSERT_EQ(vi.value, dj.value) << "round " << round;
      ASSERT_EQ(vi.opt_choice, dj.opt_choice) << "round " << round;
      // Qualitative winning region ⊇ ... : finite min-max value iff winning (run to fixpoint
      // when the initial state is losing).
      if (obj == Objective::minmax) {
        const auto q = solve_product(pg, Objective::qual);
        EXPECT_EQ(q.value[0] == 0, vi.value[0] != kInf) << "round " << round;
      }
    }
  }
}

TEST(ExplicitEngine, DeadlineStopsValueIteration) {
  const ProductGame pg = diamond();
  ExplicitOptions o;
  o.deadline = quasar::Deadline::after_seconds(-1);
  EXPECT_THROW(solve_product(pg, Objective::minmax, o), quasar::Error);
}

}  // namespace
