// Differential test: random small PDDL problems over domains/franka-hri.pddl (and the
// alternating variant) with random LTLf formulas over their propositions, seeded; a quarter
// of them drawn from larger worlds. On every game every engine variant runs — symbolic value
// iteration and cost-layered on both relation modes (monolithic and partitioned), both
// product domains and both relation forms; explicit value iteration, Dijkstra and the
// compact engine on both domains — and agrees with the explicit engine at every reachable
// product state (values, optimal operators, iteration counts); the checker accepts every
// strategy.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "ltlf/translate.hpp"
#include "pddl/pddl.hpp"
#include "random_franka.hpp"
#include "symbolic_test_util.hpp"
#include "tests/common/workload.hpp"

namespace quasar::synth::symtest {
namespace {

constexpr int kGames = quasar::test::workload(1000, 120);
constexpr std::uint32_t kLarge = 100;  // product states of a "larger" game

using randgame::random_formula;
using randgame::random_problem;
using randgame::RandomProblem;
using randgame::read_file;

TEST(SymbolicRandom, AgreesWithExplicitOnRandomGames) {
  const std::string dir = std::string(QUASAR_SOURCE_DIR) + "/domains/";
  const std::string domain = read_file(dir + "franka-hri.pddl");
  const std::string domain_alt = read_file(dir + "franka-hri-alternating.pddl");
  ASSERT_FALSE(domain.empty());
  ASSERT_FALSE(domain_alt.empty());
  std::mt19937 rng(20261213);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int winning = 0, losing = 0, large = 0;
  for (int n = 0; n < kGames; ++n) {
    const RandomProblem p = random_problem(rng, n % 4 == 3 ? 1 : 0);
    game::ArenaOptions ao;
    const int tm = pick(0, 9);
    if (tm == 7) ao.turns = game::TurnModel::sequential;
    if (tm == 8) ao.human_bound = std::uint32_t(pick(1, 2));
    if (tm == 9) {
      ao.turns = game::TurnModel::alternating;
      ao.human_bound = std::uint32_t(pick(1, 2));
    }
    pddl::TranslateOptions to;
    to.numeric_overrides["weight"] = pick(1, 3);
    const std::string text = p.pddl();
    SCOPED_TRACE("game " + std::to_string(n) + ":\n" + text);
    GameCase s;
    s.arena = game::make_arena(
        pddl::translate_text(ao.turns == game::TurnModel::alternating ? domain_alt : domain, text,
                             to),
        ao);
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
    const Objective obj =
        std::array{Objective::minmax, Objective::coop, Objective::qual}[std::size_t(n % 3)];
    const Outcome o = compare_engines(s, obj, {TrMode::monolithic, TrMode::partitioned});
    (o.value == dd::kInf ? losing : winning)++;
    if (s.product->graph.num_states() > kLarge) ++large;
    if (::testing::Test::HasFailure()) break;  // one broken game is enough to debug
  }
  // The generator must produce both kinds of games, or the test proves little.
  EXPECT_GT(winning, kGames / 10);
  EXPECT_GT(losing, kGames / 20);
  EXPECT_GT(large, kGames / 10) << "too few games with more than " << kLarge << " product states";
}

}  // namespace
}  // namespace quasar::synth::symtest
