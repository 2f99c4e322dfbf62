// `--engine auto` through the pipeline: the default engine of a scenario, what it reads
// off the world, and that its pick gives the named engines' values and reports the engine
// that ran.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/pipeline.hpp"
#include "io/report.hpp"
#include "io/scenario.hpp"

namespace {

using quasar::io::RunOptions;
using quasar::io::Scenario;
using quasar::synth::Engine;
using quasar::synth::Objective;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

TEST(EngineChoicePipeline, AutoIsTheDefaultAndReadsTheWorld) {
  Scenario sc = quasar::io::load_scenario(example("iros23/varying_locs/p00.json"));
  EXPECT_EQ(sc.engine, Engine::automatic);
  auto r = quasar::io::run_pipeline(sc);
  ASSERT_TRUE(r->engine_choice.has_value());
  const auto& e = r->engine_choice->estimate;
  // p00: the robot's mode (18 values) and three boxes' places (8 each); DFA of F(..) & F(..).
  EXPECT_EQ(e.state_variables, 4u);
  EXPECT_EQ(e.multi_valued, 4u);
  EXPECT_EQ(e.game_states, 18.0 * 8 * 8 * 8);
  EXPECT_EQ(e.human_operators, 18u);
  EXPECT_EQ(e.dfa_states, r->dfa.num_states());
  EXPECT_EQ(e.explicit_work, e.game_states * e.dfa_states * 19);
  EXPECT_STREQ(r->solver->name, "explicit-compact");
  EXPECT_EQ(r->scenario.engine, Engine::explicit_state);  // reports name the engine that ran
  EXPECT_EQ(r->solution->initial_value(), 24);
  const auto j = quasar::io::result_json(*r);
  EXPECT_EQ(j["engine"], "explicit");
  EXPECT_EQ(j["engine_choice"]["solver"], "explicit-compact");
  EXPECT_EQ(j["engine_choice"]["store"], "compact");
  EXPECT_EQ(j["engine_choice"]["estimates"]["multi_valued_variables"], 4);
  // A named engine: no choice made.
  sc.engine = Engine::explicit_state;
  auto named = quasar::io::run_pipeline(sc);
  EXPECT_FALSE(named->engine_choice.has_value());
  EXPECT_TRUE(quasar::io::result_json(*named)["engine_choice"].is_null());
  EXPECT_EQ(named->solution->iterations(), r->solution->iterations());
}

// Auto's value equals both engines' on the reference's test worlds (min-max, coop, qual,
// regret), and the checker certifies its strategy.
TEST(EngineChoicePipeline, SameValuesAsTheNamedEngines) {
  struct Case {
    const char* file;
    Objective objective;
  };
  for (const Case& c : std::vector<Case>{{"tests/games/minmax-1.json", Objective::minmax},
                                         {"tests/games/minmax-2.json", Objective::minmax},
                                         {"tests/games/minmax-2.json", Objective::coop},
                                         {"tests/games/minmax-2.json", Objective::qual},
                                         {"tests/regret/issue3-p00.json", Objective::regret},
                                         {"iros23/simple_problem.json", Objective::minmax}}) {
    SCOPED_TRACE(c.file);
    Scenario sc = quasar::io::load_scenario(example(c.file));
    sc.objective = c.objective;
    sc.algorithm.reset();
    auto value = [&](Engine e) {
      Scenario s = sc;
      s.engine = e;
      auto r = quasar::io::run_pipeline(s);
      if (r->regret) {
        EXPECT_TRUE(!r->regret_check || r->regret_check->ok);
        return r->regret->report().regret;
      }
      EXPECT_TRUE(r->check && r->check->ok);
      return r->solution->initial_value();
    };
    const auto a = value(Engine::automatic);
    EXPECT_EQ(a, value(Engine::explicit_state));
    EXPECT_EQ(a, value(Engine::symbolic));
  }
}

TEST(EngineChoicePipeline, StochasticRunsOnTheExplicitEngine) {
  Scenario sc = quasar::io::load_scenario(example("tests/games/minmax-2.json"));
  sc.objective = Objective::expected;
  sc.human_model = quasar::settings::HumanModel::stochastic;
  sc.algorithm.reset();
  auto r = quasar::io::run_pipeline(sc);
  EXPECT_EQ(r->scenario.engine, Engine::explicit_state);
  EXPECT_EQ(quasar::io::result_json(*r)["engine"], "explicit");
}

}  // namespace

namespace {

// The human-bound counter multiplies the states but is not a multi-valued variable: a world
// of 3 boxes with a bound has 4, as without one.
TEST(EngineChoicePipeline, TheBoundCounterIsNotMultiValued) {
  Scenario sc = quasar::io::load_scenario(example("iros23/varying_locs/p00.json"));
  sc.human_bound = 2;
  auto r = quasar::io::run_pipeline(sc);
  ASSERT_TRUE(r->engine_choice.has_value());
  EXPECT_EQ(r->engine_choice->estimate.state_variables, 5u);
  EXPECT_EQ(r->engine_choice->estimate.multi_valued, 4u);
  EXPECT_EQ(r->engine_choice->estimate.game_states, 18.0 * 8 * 8 * 8 * 3);
}

}  // namespace
