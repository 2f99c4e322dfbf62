// Differential test on random small games (seeded; random_franka.hpp): the explicit oracle
// and the fast engine report the same min budget, budget, cooperative optimum, regret and
// (when counted) the same G^u / G^br counts and ba sets; the independent checker accepts
// both strategies (replay of every human behaviour + optimality certificate); on the tiny
// games the brute-force evaluation of the paper's definition gives the same regret.
#include <gtest/gtest.h>

#include "pddl/pddl.hpp"
#include "random_franka.hpp"
#include "regret_test_util.hpp"
#include "synth/regret_checker.hpp"
#include "tests/common/workload.hpp"

namespace quasar::synth::regtest {
namespace {

constexpr int kGames = quasar::test::workload(1100, 120);

void expect_same_counts(const std::optional<RegretGraphCounts>& a,
                        const std::optional<RegretGraphCounts>& b) {
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->states, b->states);
  EXPECT_EQ(a->leaves, b->leaves);
  EXPECT_EQ(a->edges, b->edges);
  EXPECT_EQ(a->leaf_values, b->leaf_values);
  EXPECT_EQ(a->fp_layer, b->fp_layer);
}

TEST(RegretRandom, EnginesCheckerAndBruteForceAgree) {
  const std::string domain =
      randgame::read_file(std::string(QUASAR_SOURCE_DIR) + "/domains/franka-hri.pddl");
  ASSERT_FALSE(domain.empty());
  std::mt19937 rng(20261215);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int solved = 0, losing = 0, brute = 0, positive = 0;
  for (int n = 0; n < kGames; ++n) {
    const randgame::RandomProblem p = randgame::random_problem(rng);
    pddl::TranslateOptions to;
    to.numeric_overrides["weight"] = pick(1, 3);
    const std::string text = p.pddl();
    SCOPED_TRACE("game " + std::to_string(n) + ":\n" + text);
    auto s = std::make_unique<GameCase>();
    s->arena = game::make_arena(pddl::translate_text(domain, text, to));
    std::vector<std::string> aps = randgame::propositions(p);
    std::shuffle(aps.begin(), aps.end(), rng);
    aps.resize(std::min<std::size_t>(aps.size(), std::size_t(pick(1, 3))));
    const std::string formula = randgame::random_formula(rng, aps, pick(1, 3));
    SCOPED_TRACE("formula " + formula);
    s->dfa = std::make_unique<ltlf::Dfa>(ltlf::translate(formula, *s->mgr));
    s->finish();

    RegretOptions o;
    switch (pick(0, 3)) {
      case 0:
        o.budget.factor = {3, 2};
        break;
      case 1:
        o.budget.factor = {2, 1};
        break;
      default:
        break;  // 1.25
    }
    auto ref = solve_regret_explicit(input_of(*s), o);
    const RegretReport& rr = ref->report();
    if (rr.min_budget == dd::kInf) {
      ++losing;
      EXPECT_EQ(rr.regret, dd::kInf);
      continue;
    }
    if (pick(0, 2) == 0) {
      o.budget.budget = rr.min_budget + pick(0, 4);  // a given B, as scenario 1 of the paper
      ref = solve_regret_explicit(input_of(*s), o);
    }
    o.algorithm = RegretAlgorithm::fast;
    o.count_graphs = n % 2 == 0;
    auto fast = solve_regret_fast(input_of(*s), o);
    const RegretReport& r0 = ref->report();
    const RegretReport& r1 = fast->report();
    ++solved;
    EXPECT_EQ(r1.min_budget, r0.min_budget);
    EXPECT_EQ(r1.budget, r0.budget);
    EXPECT_EQ(r1.coop_value, r0.coop_value);
    EXPECT_EQ(r1.regret, r0.regret);
    if (r0.regret > 0 && r0.regret != dd::kInf) ++positive;
    if (o.count_graphs) {
      expect_same_counts(r1.graph_of_utility, r0.graph_of_utility);
      expect_same_counts(r1.graph_of_best_response, r0.graph_of_best_response);
      EXPECT_EQ(r1.best_alternatives, r0.best_alternatives);
    }
    const CheckGame cg{*s->game, s->view};
    for (const RegretSolution* sol : {ref.get(), fast.get()}) {
      RegretCheckOptions co;
      co.all_optimal = pick(0, 1) == 1;
      const RegretCheckResult c = check_regret_strategy(cg, r0.budget, r0.regret, *sol, co);
      EXPECT_TRUE(c.ok) << c.message;
      EXPECT_TRUE(c.optimality_certified) << c.message;
    }
    if (const auto bf = brute_force_regret(cg, r0.budget, 200'000)) {
      ++brute;
      EXPECT_EQ(*bf, r0.regret);
    }
    if (::testing::Test::HasFailure()) break;  // one broken game is enough to debug
  }
  // The generator must produce winning games, losing ones, tiny ones and positive regrets.
  EXPECT_GE(solved, kGames * 9 / 20);  // ≥ 500 solved games in the release build
  EXPECT_GT(losing, 0);
  EXPECT_GT(brute, kGames / 10);
  EXPECT_GT(positive, kGames / 50);
  std::printf("regret random: %d solved, %d losing, %d brute-forced, %d with regret > 0\n", solved,
              losing, brute, positive);
}

}  // namespace
}  // namespace quasar::synth::regtest
