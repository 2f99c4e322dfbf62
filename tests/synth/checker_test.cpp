// The independent checker on a hand-built game: accepts the engines' strategies, rejects
// mutated ones (cycle, dead end, disabled operator, wrong value, false optimality claims).
#include "synth/checker.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "graph_builder.hpp"
#include "synth/explicit.hpp"

namespace {

using quasar::dd::kInf;
using quasar::game::DfaView;
using quasar::game::ExplicitGame;
using quasar::game::ProductGame;
using quasar::synth::CheckGame;
using quasar::synth::Objective;

using quasar::synth::testing::ChoiceSpec;

// Game state i has the single variable value i; the task holds at state `goal`.
struct Fixture {
  std::shared_ptr<ExplicitGame> game = std::make_shared<ExplicitGame>();
  std::shared_ptr<ProductGame> product = std::make_shared<ProductGame>();
  DfaView dfa;

  Fixture(const std::vector<std::vector<ChoiceSpec>>& states, std::uint32_t goal) {
    auto& g = game->graph;
    quasar::synth::testing::build_graph(states, g);
    game->num_vars = 1;
    for (std::uint32_t i = 0; i < states.size(); ++i) game->state_values.push_back(i);
    dfa.num_states = 2;
    dfa.initial = 0;
    dfa.accepting = {0, 1};
    dfa.props = {quasar::game::Proposition{"goal", 0, goal}};
    dfa.step = [](std::uint32_t z, std::span<const bool> label) -> std::uint32_t {
      return (z == 1 || label[0]) ? 1 : 0;
    };
    // Product: (s, 0) for s != goal, (goal, 1) accepting — every state is reachable here.
    product->graph = g;
    product->accepting.assign(states.size(), 0);
    product->accepting[goal] = 1;
    for (std::uint32_t i = 0; i < states.size(); ++i) {
      product->game_state.push_back(i);
      product->dfa_state.push_back(i == goal ? 1 : 0);
    }
  }
  CheckGame check_game() const { return CheckGame{*game, dfa}; }
};

// s0: op5 (1) -> {1,2}, op2 (3) -> {3}; s1: op0 (1) -> {3}; s2: op0 (2) -> {3}, op1 (1) -> {2}.
Fixture diamond() {
  return Fixture({{{5, 1, {1, 2}}, {2, 3, {3}}}, {{0, 1, {3}}}, {{0, 2, {3}}, {1, 1, {2}}}, {}}, 3);
}

// The solution's strategy with some states overridden (state value -> operators). State 0
// plays op5 by default here, so that s1 and s2 are in the outcome.
quasar::synth::StrategyFn mutate(const quasar::synth::Solution& sol,
                                 std::map<std::uint32_t, std::vector<std::uint32_t>> over) {
  return [&sol, over](std::span<const std::uint32_t> s, std::uint32_t z) {
    auto it = over.find(s[0]);
    if (it != over.end()) return it->second;
    return sol.optimal_ops(s, z);
  };
}

TEST(Checker, AcceptsEngineStrategies) {
  Fixture f = diamond();
  for (auto obj : {Objective::minmax, Objective::coop, Objective::qual}) {
    auto sol = quasar::synth::solve_explicit(f.game, f.product, obj);
    for (bool all : {false, true}) {
      quasar::synth::CheckOptions o;
      o.all_optimal = all;
      const auto r = quasar::synth::check_solution(f.check_game(), *sol, o);
      EXPECT_TRUE(r.ok) << r.message;
      if (obj == Objective::minmax) {
        EXPECT_EQ(r.achieved, 3);
        EXPECT_TRUE(r.optimality_certified);
      }
      if (obj == Objective::coop) {
        EXPECT_EQ(r.achieved, 2);
      }
    }
  }
}

TEST(Checker, RejectsMutatedStrategies) {
  Fixture f = diamond();
  auto sol = quasar::synth::solve_explicit(f.game, f.product, Objective::minmax);
  const auto g = f.check_game();
  const auto vals = [&](std::span<const std::uint32_t> s, std::uint32_t z) {
    return sol->value(s, z);
  };
  // Self-loop at s2: the outcome has a cycle.
  auto r = quasar::synth::check_strategy(g, Objective::minmax, 3,
                                         mutate(*sol, {{0, {5}}, {2, {1}}}), vals);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("cycle"), std::string::npos) << r.message;
  // No action at s1: dead end.
  r = quasar::synth::check_strategy(g, Objective::minmax, 3, mutate(*sol, {{0, {5}}, {1, {}}}),
                                    vals);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("dead end"), std::string::npos) << r.message;
  // An operator that is not enabled at s0.
  r = quasar::synth::check_strategy(g, Objective::minmax, 3, mutate(*sol, {{0, {0}}}), vals);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("not enabled"), std::string::npos) << r.message;
  // A wrong claimed value.
  r = quasar::synth::check_strategy(g, Objective::minmax, 2, mutate(*sol, {{0, {5}}}), vals);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("worst-case cost is 3"), std::string::npos) << r.message;
  // A worse (but winning) action and a matching, too-high claim: replay passes, the
  // optimality certificate fails.
  Fixture h({{{5, 1, {1}}, {2, 4, {3}}}, {{0, 1, {3}}}, {}, {}}, 3);
  auto sh = quasar::synth::solve_explicit(h.game, h.product, Objective::minmax);
  ASSERT_EQ(sh->initial_value(), 2);
  const auto hvals = [&](std::span<const std::uint32_t> s, std::uint32_t z) {
    return s[0] == 0 ? quasar::dd::Value(4) : sh->value(s, z);
  };
  r = quasar::synth::check_strategy(h.check_game(), Objective::minmax, 4, mutate(*sh, {{0, {2}}}),
                                    hvals);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("not optimal"), std::string::npos) << r.message;
  // Claiming "no winning strategy" on a winning game.
  r = quasar::synth::check_strategy(g, Objective::minmax, kInf, mutate(*sol, {{0, {}}}), vals);
  EXPECT_FALSE(r.ok);
}

TEST(Checker, ConfirmsLosingGames) {
  // s0: op0 -> {0, 1}: the human can loop forever; goal = 1.
  Fixture f({{{0, 1, {0, 1}}}, {}}, 1);
  auto sol = quasar::synth::solve_explicit(f.game, f.product, Objective::minmax);
  EXPECT_EQ(sol->initial_value(), kInf);
  auto r = quasar::synth::check_solution(f.check_game(), *sol);
  EXPECT_TRUE(r.ok) << r.message;
  auto coop = quasar::synth::solve_explicit(f.game, f.product, Objective::coop);
  EXPECT_EQ(coop->initial_value(), 1);
  r = quasar::synth::check_solution(f.check_game(), *coop);
  EXPECT_TRUE(r.ok) << r.message;
  // Qualitative: losing, confirmed by the checker's own attractor.
  auto q = quasar::synth::solve_explicit(f.game, f.product, Objective::qual);
  EXPECT_EQ(q->initial_value(), kInf);
  EXPECT_TRUE(quasar::synth::check_solution(f.check_game(), *q).ok);
}

TEST(Checker, LookupByStateValues) {
  Fixture f = diamond();
  auto sol = quasar::synth::solve_explicit(f.game, f.product, Objective::minmax);
  const std::uint32_t s2[] = {2};
  EXPECT_EQ(sol->value(s2, 0), 2);
  EXPECT_EQ(sol->value(s2, 1), kInf);  // not in the product
  EXPECT_EQ(sol->optimal_ops(s2, 0), (std::vector<std::uint32_t>{0}));
  const std::uint32_t s0[] = {0};
  EXPECT_EQ(sol->optimal_ops(s0, 0), (std::vector<std::uint32_t>{2, 5}));
}

}  // namespace
