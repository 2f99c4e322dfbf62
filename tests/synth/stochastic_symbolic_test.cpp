// The symbolic engine of the stochastic human (synth/stochastic_symbolic.cpp) against the
// explicit one on random small franka worlds with random LTLf tasks: the same exact values
// (both objectives), the same almost-sure region (BDD fixed point vs explicit), the ADD
// fixed point a lower bound within 10^-3 of the exact value where the ADD model is the
// explicit MDP, and the ADD policy optimal (kept by the policy iteration) on most games.
#include <gtest/gtest.h>

#include <random>

#include "ltlf/translate.hpp"
#include "pddl/pddl.hpp"
#include "random_franka.hpp"
#include "symbolic_test_util.hpp"
#include "synth/registry.hpp"
#include "synth/stochastic.hpp"

namespace quasar::synth::symtest {
namespace {

using randgame::random_formula;
using randgame::random_problem;
using randgame::RandomProblem;
using randgame::read_file;

SolveOutput run_row(const GameCase& s, Objective o, Engine e, const HumanDistribution& h,
                    std::optional<std::int64_t> budget = std::nullopt) {
  SolverRequest q;
  q.objective = o;
  q.engine = e;
  SolveSettings ss;
  ss.objective = o;
  ss.human = &h;
  ss.budget.budget = budget;
  return solve(choose_solver(q), SolveInput{s.arena, *s.dfa, s.view, s.game}, ss);
}

void expect_close_below(const std::optional<Rational>& bound, const Rational& value) {
  ASSERT_TRUE(bound.has_value());
  EXPECT_LE(*bound, value);
  EXPECT_LE((value - *bound).to_double(), 1e-3)
      << bound->to_string() << " vs " << value.to_string();
}

TEST(StochasticSymbolic, AgreesWithExplicitOnRandomGames) {
  const std::string domain = read_file(std::string(QUASAR_SOURCE_DIR) + "/domains/franka-hri.pddl");
  ASSERT_FALSE(domain.empty());
  std::mt19937 rng(20261221);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int finishing = 0, not_almost_sure = 0, optimal = 0;
  constexpr int kGames = 40;
  for (int n = 0; n < kGames; ++n) {
    const RandomProblem p = random_problem(rng, 0);
    game::ArenaOptions ao;
    if (pick(0, 3) == 0) ao.turns = game::TurnModel::sequential;
    if (pick(0, 2) == 0) ao.human_bound = std::uint32_t(pick(0, 2));
    pddl::TranslateOptions to;
    to.numeric_overrides["weight"] = pick(1, 3);
    const std::string text = p.pddl();
    SCOPED_TRACE("game " + std::to_string(n) + ":\n" + text);
    GameCase s;
    s.arena = game::make_arena(pddl::translate_text(domain, text, to), ao);
    std::vector<std::string> aps;
    for (std::size_t b = 0; b < p.box_init.size(); ++b) {
      for (const auto& l : p.robot_locs) aps.push_back("p" + std::to_string(b) + l.substr(1));
      for (const auto& l : p.human_locs) aps.push_back("p" + std::to_string(b) + l.substr(1));
    }
    std::shuffle(aps.begin(), aps.end(), rng);
    aps.resize(std::min<std::size_t>(aps.size(), std::size_t(pick(1, 3))));
    const std::string formula = random_formula(rng, aps, pick(1, 3));
    SCOPED_TRACE("formula " + formula);
    s.dfa = std::make_unique<ltlf::Dfa>(ltlf::translate(formula, *s.mgr));
    s.finish();
    HumanDistribution h;
    h.intervention = Rational(pick(0, 10), 10);
    SCOPED_TRACE("P = " + h.intervention.to_string());

    const SolveOutput ex = run_row(s, Objective::expected, Engine::explicit_state, h);
    const SolveOutput sy = run_row(s, Objective::expected, Engine::symbolic, h);
    const ExpectedResult& a = *ex.expected;
    const ExpectedResult& b = *sy.expected;
    ASSERT_TRUE(b.symbolic.has_value());
    EXPECT_EQ(a.initial_almost_sure, b.initial_almost_sure);
    std::uint64_t as = 0;
    for (std::uint8_t x : a.almost_sure) as += x;
    EXPECT_EQ(double(as), b.symbolic->almost_sure_states);
    EXPECT_TRUE(b.symbolic->exact_model);
    if (a.initial_almost_sure) {
      ++finishing;
      EXPECT_EQ(a.value(), b.value());
      expect_close_below(b.symbolic->lower_bound, b.value());
      optimal += b.symbolic->proposal_optimal;
    } else {
      ++not_almost_sure;
      EXPECT_EQ(a.max_probability(), b.max_probability());
      EXPECT_FALSE(b.symbolic->lower_bound.has_value());
    }
    const std::int64_t budget = pick(0, 12);
    const SolveOutput pe = run_row(s, Objective::probability, Engine::explicit_state, h, budget);
    const SolveOutput ps = run_row(s, Objective::probability, Engine::symbolic, h, budget);
    EXPECT_EQ(pe.budget_probability->value(), ps.budget_probability->value());
    expect_close_below(ps.budget_probability->symbolic->lower_bound,
                       ps.budget_probability->value());
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(finishing, kGames / 4);
  EXPECT_GT(not_almost_sure, 0);
  EXPECT_GE(optimal, finishing * 3 / 4);  // the ADD policy needs no exact improvement
}

}  // namespace
}  // namespace quasar::synth::symtest
