// The stochastic human on the reference worlds of REFERENCE-SEMANTICS.md §8.1 with
// P in {0.1, 0.5, 0.9}: every result checked by the independent checker, the sandwich
// cooperative value <= expected <= min budget, the budget-bounded probability at the min
// budget (1) and below it (< 1), P = 0 against the min budget with human bound 0, and
// 10^4 sampled plays whose mean energy / success rate lie within their 95 % confidence
// intervals of the computed values.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "play/simulate.hpp"

namespace quasar::io {
namespace {

std::string world(const std::string& name) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/tests/games/minmax-" + name + ".json";
}

std::unique_ptr<RunResult> run(const std::string& name, synth::Objective objective,
                               std::optional<Rational> p = std::nullopt,
                               std::optional<std::int64_t> budget = std::nullopt,
                               std::optional<std::uint32_t> bound = std::nullopt) {
  Scenario sc = load_scenario(world(name));
  sc.objective = objective;
  sc.algorithm.reset();  // the stochastic objectives have one algorithm
  sc.intervention_probability = p;
  sc.budget = budget;
  if (bound) sc.human_bound = bound;
  RunOptions ro;
  ro.verify = true;
  return run_pipeline(sc, ro);
}

std::optional<std::int64_t> classic_value(const std::string& name, synth::Objective o,
                                          std::optional<std::uint32_t> bound = std::nullopt) {
  auto r = run(name, o, std::nullopt, std::nullopt, bound);
  if (!r->winning()) return std::nullopt;
  return r->solution->initial_value();
}

const char* const kWorlds[] = {"1", "2", "3", "4", "arch1", "arch2"};

TEST(StochasticWorlds, CheckedAndSandwichedBetweenCoopAndMinBudget) {
  const Rational ps[] = {Rational(1, 10), Rational(1, 2), Rational(9, 10)};
  int finished = 0;
  for (const char* w : kWorlds) {
    SCOPED_TRACE(w);
    const auto coop = classic_value(w, synth::Objective::coop);
    const auto minmax = classic_value(w, synth::Objective::minmax);
    ASSERT_TRUE(coop.has_value());
    for (const Rational& p : ps) {
      SCOPED_TRACE(p.to_string());
      auto r = run(w, synth::Objective::expected, p);
      EXPECT_STREQ(r->solver->name, "stochastic-expected");  // through the registry
      ASSERT_TRUE(r->stochastic_check.has_value());
      EXPECT_TRUE(r->stochastic_check->ok) << r->stochastic_check->message;
      const synth::ExpectedResult& e = *r->expected;
      // A min-max strategy finishes against every human, so almost surely.
      if (minmax) {
        EXPECT_TRUE(e.initial_almost_sure);
      }
      if (!e.initial_almost_sure) {
        EXPECT_LT(e.max_probability(), Rational(1));
        continue;
      }
      ++finished;
      EXPECT_LE(Rational(*coop), e.value());
      if (minmax) {
        EXPECT_LE(e.value(), Rational(*minmax));
      }
      if (!minmax) continue;
      // Within the min budget the min-max strategy always finishes; below it, the human's
      // worst play has positive probability.
      auto at = run(w, synth::Objective::probability, p, *minmax);
      EXPECT_STREQ(at->solver->name, "stochastic-budget");
      EXPECT_TRUE(at->stochastic_check->ok) << at->stochastic_check->message;
      EXPECT_EQ(at->budget_probability->value(), Rational(1));
      auto below = run(w, synth::Objective::probability, p, *minmax - 1);
      EXPECT_TRUE(below->stochastic_check->ok) << below->stochastic_check->message;
      EXPECT_LT(below->budget_probability->value(), Rational(1));
    }
  }
  EXPECT_GE(finished, 9);
}

TEST(StochasticWorlds, NeverIntervenesEqualsMinBudgetWithoutInterventions) {
  for (const char* w : kWorlds) {
    SCOPED_TRACE(w);
    const auto k0 = classic_value(w, synth::Objective::minmax, 0u);
    auto r = run(w, synth::Objective::expected, Rational(0));
    ASSERT_TRUE(k0.has_value());
    ASSERT_TRUE(r->expected->initial_almost_sure);
    EXPECT_EQ(r->expected->value(), Rational(*k0));
    EXPECT_TRUE(r->stochastic_check->ok);
  }
}

TEST(StochasticWorlds, HumanBoundIsRespected) {
  // With K = 0 the human never moves, whatever P: the same value as P = 0.
  for (const char* w : {"2", "arch1"}) {
    auto free = run(w, synth::Objective::expected, Rational(0));
    auto bounded = run(w, synth::Objective::expected, Rational(9, 10), std::nullopt, 0u);
    EXPECT_EQ(free->expected->value(), bounded->expected->value()) << w;
    // K = 1: the counter is part of the state, and the result is checked. (No order
    // between K values: an intervention can help the robot as well as hinder it.)
    auto one = run(w, synth::Objective::expected, Rational(9, 10), std::nullopt, 1u);
    EXPECT_TRUE(one->stochastic_check->ok) << one->stochastic_check->message;
    EXPECT_GT(one->product->graph.num_states(), bounded->product->graph.num_states()) << w;
  }
}

constexpr std::uint64_t kSeed = 2027;

bool within(double x, const play::Interval& ci) {
  return ci.low <= x && x <= ci.high;
}

TEST(StochasticWorlds, SampledPlaysAgreeWithTheComputedValues) {
  const Rational ps[] = {Rational(1, 10), Rational(1, 2), Rational(9, 10)};
  for (const char* w : kWorlds) {
    for (const Rational& p : ps) {
      SCOPED_TRACE(std::string(w) + " P=" + p.to_string());
      play::SimulateOptions so;
      so.plays = 10000;
      // A 95 % interval misses about one check in twenty by chance: the seed is fixed so
      // the test is deterministic; a wrong value (a few intervals off) fails with any seed.
      so.seed = kSeed;
      auto r = run(w, synth::Objective::expected, p);
      if (r->expected->initial_almost_sure) {
        const play::Simulation s = play::simulate_expected(*r->mdp, *r->expected, so);
        EXPECT_EQ(s.successes, s.plays);
        EXPECT_TRUE(within(r->expected->value().to_double(), s.energy_ci))
            << r->expected->value().to_double() << " vs " << s.mean_energy;
      }
      const auto coop = classic_value(w, synth::Objective::coop);
      auto b = run(w, synth::Objective::probability, p, *coop + 2);
      const play::Simulation s = play::simulate_budget(*b->mdp, *b->budget_probability, so);
      EXPECT_TRUE(within(b->budget_probability->value().to_double(), s.success_ci))
          << b->budget_probability->value().to_double() << " vs " << s.success_rate;
    }
  }
}

TEST(StochasticWorlds, SymbolicEngineEqualsExplicit) {
  // (labelled slow: about 5 s.) Both objectives; the ADD fixed point is a lower bound within 10^-4
  // and its policy is optimal on these worlds (no exact improvement needed).
  const Rational ps[] = {Rational(1, 10), Rational(1, 2), Rational(9, 10)};
  // arch2 is left out: its ADD iteration takes about 20 s (docs/benchmarks.md).
  for (const char* w : {"1", "2", "3", "4", "arch1"}) {
    for (const Rational& p : ps) {
      SCOPED_TRACE(std::string(w) + " P = " + p.to_string());
      auto e = run(w, synth::Objective::expected, p);
      Scenario sc = load_scenario(world(w));
      sc.objective = synth::Objective::expected;
      sc.algorithm.reset();
      sc.intervention_probability = p;
      sc.engine = synth::Engine::symbolic;
      auto s = run_pipeline(sc);
      EXPECT_STREQ(s->solver->name, "stochastic-symbolic-expected");
      ASSERT_TRUE(s->stochastic_check && s->stochastic_check->ok);
      ASSERT_TRUE(e->expected->initial_almost_sure);
      EXPECT_EQ(s->expected->value(), e->expected->value());
      const auto& sym = *s->expected->symbolic;
      EXPECT_TRUE(sym.proposal_optimal);
      EXPECT_TRUE(sym.exact_model);
      EXPECT_LE(*sym.lower_bound, s->expected->value());
      EXPECT_LT((s->expected->value() - *sym.lower_bound).to_double(), 1e-4);
      sc.objective = synth::Objective::probability;
      // A budget near the expected energy: a probability strictly between 0 and 1 mostly.
      const auto budget = std::int64_t(e->expected->value().to_double());
      sc.budget = budget;
      auto sb = run_pipeline(sc);
      auto eb = run(w, synth::Objective::probability, p, budget);
      EXPECT_EQ(sb->budget_probability->value(), eb->budget_probability->value());
      EXPECT_LE(*sb->budget_probability->symbolic->lower_bound, sb->budget_probability->value());
      EXPECT_LT((sb->budget_probability->value() - *sb->budget_probability->symbolic->lower_bound)
                    .to_double(),
                1e-4);
    }
  }
}

TEST(StochasticWorlds, SettingsErrors) {
  Scenario sc = load_scenario(world("2"));
  sc.objective = synth::Objective::expected;
  sc.human_model = settings::HumanModel::adversarial;
  EXPECT_THROW(run_pipeline(sc), Error);
  sc.human_model.reset();
  sc.human_weights["human-fly"] = Rational(1);
  try {
    run_pipeline(sc);
    ADD_FAILURE() << "an unknown human action was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("human-fly"), std::string::npos) << e.what();
  }
  sc.human_weights.clear();
  sc.objective = synth::Objective::probability;
  EXPECT_THROW(run_pipeline(sc), Error);  // no budget
  sc.objective = synth::Objective::minmax;
  sc.intervention_probability = Rational(1, 3);
  EXPECT_THROW(run_pipeline(sc), Error);  // P without the stochastic human
  sc.intervention_probability.reset();
  sc.objective = synth::Objective::expected;
  sc.algorithm = Algorithm::dijkstra;  // one algorithm
  EXPECT_THROW(run_pipeline(sc), Error);
}

TEST(StochasticWorlds, ScenarioKeys) {
  const Scenario sc = parse_scenario(
      R"js({"problem": "p.pddl", "task": "F(a)", "objective": "expected",
          "human_model": "stochastic", "intervention_probability": 0.1,
          "human_weights": {"Human-Move": "2/3"}})js",
      "/tmp", "s.json");
  EXPECT_EQ(sc.intervention_probability, Rational(1, 10));
  EXPECT_EQ(sc.human_weights.at("human-move"), Rational(2, 3));
  EXPECT_EQ(sc.human_model, settings::HumanModel::stochastic);
  EXPECT_THROW(
      parse_scenario(R"js({"problem": "p", "task": "F(a)", "intervention_probability": "x"})js",
                     "/tmp", "s.json"),
      Error);
  EXPECT_THROW(parse_scenario(R"js({"problem": "p", "task": "F(a)", "human_model": "kind"})js",
                              "/tmp", "s.json"),
               Error);
}

}  // namespace
}  // namespace quasar::io
