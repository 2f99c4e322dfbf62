// `--engine auto`: the candidates a request allows on each engine (and the registry's
// messages when none fits), and the rule that picks among them.
#include "synth/engine_choice.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.hpp"

namespace {

using quasar::Error;
using quasar::ErrorKind;
using namespace quasar::synth;
using O = Objective;
using A = Algorithm;

SolverRequest request(O o, std::optional<A> a = std::nullopt,
                      std::optional<ExplicitStore> s = std::nullopt) {
  SolverRequest q;
  q.objective = o;
  q.engine = Engine::automatic;
  q.algorithm = a;
  q.store = s;
  return q;
}

std::vector<std::string> names(const std::vector<SolverChoice>& cs) {
  std::vector<std::string> out;
  for (const auto& c : cs) out.push_back(c.row->name);
  return out;
}

using Names = std::vector<std::string>;

TEST(EngineChoice, CandidatesFollowTheRequest) {
  // Nothing named: the explicit default and the symbolic engine's fastest row.
  EXPECT_EQ(names(auto_candidates(request(O::minmax))),
            (Names{"explicit-compact", "symbolic-cost-layered"}));
  EXPECT_EQ(names(auto_candidates(request(O::qual))),
            (Names{"explicit-compact", "symbolic-cost-layered"}));
  EXPECT_EQ(names(auto_candidates(request(O::regret))), (Names{"regret-fast", "regret-symbolic"}));
  EXPECT_EQ(names(auto_candidates(request(O::admissible))),
            (Names{"admissible", "admissible-symbolic"}));
  EXPECT_EQ(names(auto_candidates(request(O::expected))),
            (Names{"stochastic-expected", "stochastic-symbolic-expected"}));
  // A named algorithm or store keeps the engines that have it.
  EXPECT_EQ(names(auto_candidates(request(O::minmax, A::dijkstra))), (Names{"explicit-dijkstra"}));
  EXPECT_EQ(names(auto_candidates(request(O::minmax, A::cost_layered))),
            (Names{"symbolic-cost-layered"}));
  EXPECT_EQ(names(auto_candidates(request(O::minmax, A::vi))),
            (Names{"explicit-compact", "symbolic-vi"}));
  EXPECT_EQ(names(auto_candidates(request(O::minmax, std::nullopt, ExplicitStore::graph))),
            (Names{"explicit-vi"}));
  EXPECT_EQ(names(auto_candidates(request(O::regret, A::vi))),
            (Names{"regret-vi", "regret-symbolic"}));
}

std::string usage_message(const SolverRequest& q) {
  try {
    auto_candidates(q);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    return e.message();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(EngineChoice, NoEngineFitsGivesTheRegistrysMessage) {
  // The message of the engine that has the algorithm (it says what would fit there).
  EXPECT_EQ(usage_message(request(O::minmax, A::fast)),
            "the fast algorithm solves regret only (--objective minmax on the explicit engine: "
            "--algorithm vi or dijkstra)");
  EXPECT_EQ(usage_message(request(O::regret, A::cost_layered)),
            "the cost-layered algorithm solves minmax, coop, qual, admissible, admissible-winning "
            "and best-effort only (--objective regret on the symbolic engine: --algorithm vi)");
  EXPECT_EQ(usage_message(request(O::minmax, A::dijkstra, ExplicitStore::compact)),
            "the compact explicit store runs vi only (--algorithm dijkstra needs another store)");
}

WorldEstimate world(std::uint64_t multi_valued, double work) {
  WorldEstimate e;
  e.multi_valued = multi_valued;
  e.state_variables = multi_valued;
  e.explicit_work = work;
  e.game_states = work;
  e.dfa_states = 1;
  return e;
}

TEST(EngineChoice, SymbolicOnlyForFewVariablesAndMuchExplicitWork) {
  const auto minmax = auto_candidates(request(O::minmax));
  auto pick = [&](std::uint64_t m, double w) {
    return std::string(choose_engine(minmax, O::minmax, world(m, w)).choice.row->name);
  };
  EXPECT_EQ(pick(4, 2e9), "symbolic-cost-layered");
  EXPECT_EQ(pick(4, 1e9), "symbolic-cost-layered");
  EXPECT_EQ(pick(4, 9.9e8), "explicit-compact");
  EXPECT_EQ(pick(3, 1e12), "symbolic-cost-layered");
  // Many boxes: explicit however large (the symbolic engine lost on every such point).
  EXPECT_EQ(pick(5, 1e12), "explicit-compact");
  EXPECT_EQ(pick(1, 10), "explicit-compact");
  const EngineChoice c = choose_engine(minmax, O::minmax, world(7, 1e9));
  EXPECT_EQ(c.reason, "7 multi-valued variables (more than 4): decision diagrams grow with each");
  EXPECT_EQ(c.estimate.multi_valued, 7u);
  const EngineChoice s = choose_engine(minmax, O::coop, world(4, 2e9));
  EXPECT_NE(s.reason.find("estimated explicit work 2e+09"), std::string::npos) << s.reason;
}

TEST(EngineChoice, RegretAndSingleCandidates) {
  const auto regret = auto_candidates(request(O::regret));
  EXPECT_STREQ(choose_engine(regret, O::regret, world(3, 1e15)).choice.row->name, "regret-fast");
  const auto dijkstra = auto_candidates(request(O::minmax, A::dijkstra));
  const EngineChoice c = choose_engine(dijkstra, O::minmax, world(3, 1e15));
  EXPECT_STREQ(c.choice.row->name, "explicit-dijkstra");
  EXPECT_EQ(c.reason, "only the explicit engine has a solver for this request");
  EXPECT_THROW(choose_engine({}, O::minmax, world(1, 1)), Error);
  // Admissible and stochastic objectives stay explicit even where min-max would go symbolic
  // (their symbolic rows also build the explicit product).
  for (O o : {O::admissible, O::best_effort, O::expected}) {
    const auto candidates = auto_candidates(request(o));
    ASSERT_EQ(candidates.size(), 2u) << quasar::settings::name(o);
    EXPECT_EQ(choose_engine(candidates, o, world(3, 1e15)).choice.row->engine,
              Engine::explicit_state)
        << quasar::settings::name(o);
  }
}

}  // namespace
