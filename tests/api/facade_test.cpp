// The façade (src/quasar/quasar.hpp) on the reference vectors: values, JSON report,
// strategy queries against the outcome, rollouts, DFAs, errors with positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "quasar/quasar.hpp"

namespace {

const std::string kSrc = QUASAR_SOURCE_DIR;

quasar::Problem scenario(const std::string& rel) {
  quasar::Problem p;
  p.scenario = kSrc + "/" + rel;
  return p;
}

}  // namespace

TEST(Facade, MinmaxVectorFromScenario) {
  // REFERENCE-SEMANTICS §8.1 test_adversarial_game.py: value 9, 17 iterations.
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  ASSERT_TRUE(r.winning());
  EXPECT_EQ(r.value(), 9);
  EXPECT_EQ(r.iterations(), 17u);
  const auto j = nlohmann::json::parse(r.json());
  EXPECT_EQ(j["format"], "quasar-result/1");
  EXPECT_EQ(j["value"], 9);
  EXPECT_EQ(j["iterations"], 17);
  EXPECT_EQ(j["objective"], "minmax");
}

TEST(Facade, OptionsOverrideTheScenario) {
  quasar::SolveOptions o;
  o.engine = "symbolic";
  o.verify = true;
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"), o);
  EXPECT_EQ(r.value(), 9);
  EXPECT_EQ(nlohmann::json::parse(r.json())["engine"], "symbolic");
  EXPECT_EQ(nlohmann::json::parse(r.json())["verified"], true);
}

TEST(Facade, WorldAndTaskWithoutScenario) {
  quasar::Problem p;
  p.domain = kSrc + "/domains/franka-hri.pddl";
  p.problem = kSrc + "/examples/tests/games/problem.pddl";
  p.task = "F(p01 & XF(p17))";
  p.aliases = {{"p01", "on(b0,l1)"}, {"p17", "on(b1,l7)"}};
  p.weight = 1;
  const quasar::Result r = quasar::solve(p);
  EXPECT_EQ(r.value(), 9);
}

TEST(Facade, StrategyQueriesAgreeWithTheOutcome) {
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  const auto states = r.strategy();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states[0].value, 9);
  for (const auto& s : states) {
    EXPECT_EQ(r.optimal_actions(s.atoms, s.dfa, s.k), s.optimal);
    EXPECT_EQ(r.value_at(s.atoms, s.dfa, s.k), s.value);
    if (s.accepting) {
      EXPECT_TRUE(s.optimal.empty());
      EXPECT_EQ(s.value, 0);
    } else {
      ASSERT_TRUE(s.action.has_value());
      EXPECT_EQ(*s.action, s.optimal.front());
    }
    // Each successor's DFA state is the DFA step on its atoms.
    for (const auto& succ : s.successors)
      EXPECT_EQ(states[succ.to].dfa, r.dfa_step(s.dfa, states[succ.to].atoms));
  }
  // The outcome of the min-max strategy: 16 states (as `quasar solve --strategy-out` writes).
  EXPECT_EQ(states.size(), 16u);
  const auto j = nlohmann::json::parse(r.strategy_json());
  EXPECT_EQ(j["format"], "quasar-strategy/1");
  EXPECT_EQ(j["states"].size(), states.size());
  EXPECT_TRUE(j["states"][0]["atoms"].is_array());
}

TEST(Facade, StateQueryErrorsNameTheProblem) {
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  auto atoms = r.strategy()[0].atoms;
  atoms.push_back("on(b0,l99)");
  try {
    r.optimal_actions(atoms);
    FAIL() << "expected an error";
  } catch (const quasar::Error& e) {
    EXPECT_NE(std::string(e.what()).find("on(b0,l99)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.optimal_actions(r.strategy()[0].atoms, 999), quasar::Error);
}

TEST(Facade, RolloutsPlayTheStrategy) {
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  const quasar::Rollout adv = r.rollout("adversarial");
  EXPECT_TRUE(adv.reached);
  EXPECT_EQ(adv.policy, "adversarial");
  // Against the worst human the min-max strategy spends exactly the min budget (§8.1).
  EXPECT_EQ(adv.total_cost, 9);
  // The other humans cost 5: the cooperative value of this game (§8.1, CooperativeGame
  // formula 2), which the min-max strategy realises here against every non-hostile human.
  for (const char* p : {"cooperative", "pass", "random"}) {
    const quasar::Rollout ro = r.rollout(p, 7);
    EXPECT_TRUE(ro.reached) << p;
    EXPECT_EQ(ro.total_cost, 5) << p;
    std::int64_t sum = 0;
    for (const auto& st : ro.steps) sum += st.cost;
    EXPECT_EQ(sum, ro.total_cost) << p;
  }
  EXPECT_EQ(quasar::solve(scenario("examples/tests/games/coop-2.json")).value(), 5);
  const auto j = nlohmann::json::parse(r.rollout_json("pass"));
  EXPECT_EQ(j["format"], "quasar-rollout/1");
  EXPECT_EQ(j["reached"], true);
  EXPECT_THROW(r.rollout("nice"), quasar::Error);
}

TEST(Facade, PlaysInTheViewersFormat) {
  const quasar::Result r = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  const auto play = nlohmann::json::parse(r.play_json("adversarial"));
  EXPECT_EQ(play["format"], "quasar-play");
  EXPECT_EQ(play["version"], 1);
  EXPECT_EQ(play["finished"], true);
  EXPECT_EQ(play["total_cost"], 9);  // the min budget, as the rollout above
  EXPECT_EQ(play["steps"].size(), r.rollout("adversarial").steps.size());
  EXPECT_EQ(play["initial_value"], 9);
  const std::string page = r.play_html("adversarial");
  EXPECT_NE(page.find("<svg"), std::string::npos);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  const quasar::Result lost = quasar::solve(scenario("examples/tests/games/minmax-1.json"));
  EXPECT_THROW((void)lost.play_json(), quasar::Error);
}

TEST(Facade, DfaOfAFormula) {
  const quasar::Dfa d = quasar::dfa("F(a & XF(b))");
  EXPECT_EQ(d.num_states, 3u);
  EXPECT_EQ(d.propositions, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(std::count(d.accepting.begin(), d.accepting.end(), true), 1);
  EXPECT_EQ(d.edges.size(), 5u);
  EXPECT_NE(d.hoa.find("HOA: v1"), std::string::npos);
  EXPECT_NE(d.dot.find("digraph"), std::string::npos);
}

TEST(Facade, ErrorsCarryPositions) {
  quasar::Problem p = scenario("examples/tests/games/minmax-2.json");
  p.task = "F(p01 &";
  try {
    quasar::solve(p);
    FAIL() << "expected an error";
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::input);
    ASSERT_TRUE(e.location().has_value());
    EXPECT_EQ(e.location()->file, "<task>");
    EXPECT_EQ(e.location()->line, 1);
    EXPECT_EQ(e.location()->column, 8);
  }
  quasar::SolveOptions o;
  o.objective = "maxmin";
  try {
    quasar::solve(scenario("examples/tests/games/minmax-2.json"), o);
    FAIL() << "expected an error";
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::usage);
  }
}

TEST(Facade, RegretThroughThePipeline) {
  // REFERENCE-SEMANTICS §8.2, f = 2: regret 7, min budget 8, B = 10.
  const quasar::Result r = quasar::solve(scenario("examples/tests/regret/regret-f2.json"));
  EXPECT_EQ(r.objective(), "regret");
  EXPECT_EQ(r.value(), 7);
  const auto j = nlohmann::json::parse(r.json());
  EXPECT_EQ(j["format"], "quasar-regret-result/1");
  EXPECT_EQ(j["min_budget"], 8);
  EXPECT_EQ(j["budget"], 10);
  const auto states = r.strategy();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states[0].memory, (quasar::RegretMemory{0, std::nullopt}));
  for (const auto& s : states) {
    ASSERT_TRUE(s.memory.has_value());
    EXPECT_EQ(r.optimal_actions(s.atoms, s.dfa, s.k, s.memory), s.optimal);
    EXPECT_EQ(r.value_at(s.atoms, s.dfa, s.k, s.memory), s.value);
  }
  const quasar::Rollout play = r.rollout("adversarial");
  EXPECT_TRUE(play.reached);
  ASSERT_TRUE(play.regret.has_value());
  // The adversarial human meets the regret value: utility 8 against a best alternative 1.
  EXPECT_EQ(*play.regret, 7);
  EXPECT_EQ(play.total_cost, 8);  // within the budget 10
  quasar::SolveOptions o;
  o.budget = 8;
  EXPECT_EQ(
      nlohmann::json::parse(
          quasar::solve(scenario("examples/tests/regret/regret-f2.json"), o).json())["budget"],
      8);
  // Memory is for regret strategies only.
  const quasar::Result mm = quasar::solve(scenario("examples/tests/games/minmax-2.json"));
  EXPECT_THROW(mm.optimal_actions(mm.strategy()[0].atoms, std::nullopt, std::nullopt,
                                  quasar::RegretMemory{1, std::nullopt}),
               quasar::Error);
}

TEST(Facade, BudgetOrFactorNotBoth) {
  // The one budget-or-factor check, in the façade's words (its fields, not the CLI's flags).
  quasar::SolveOptions o;
  o.objective = "regret";
  o.budget = 20;
  o.reg_factor = "1.5";
  try {
    quasar::solve(scenario("examples/tests/games/minmax-2.json"), o);
    FAIL() << "expected an error";
  } catch (const quasar::Error& e) {
    EXPECT_EQ(e.kind(), quasar::ErrorKind::usage);
    EXPECT_STREQ(e.what(), "give a budget or a reg_factor, not both");
  }
}
