// The stochastic strategy file (io/stochastic_strategy.hpp) re-checked from its text by
// the independent checker, mutations of it rejected, and the sampled rollout
// (play::sample_play) following the strategy through the MDP's outcomes.
#include "io/stochastic_strategy.hpp"

#include <gtest/gtest.h>

#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "play/simulate.hpp"

namespace quasar::io {
namespace {

std::unique_ptr<RunResult> run(const std::string& name, synth::Objective objective,
                               std::optional<std::int64_t> budget = std::nullopt) {
  Scenario sc = load_scenario(std::string(QUASAR_SOURCE_DIR) + "/examples/tests/games/minmax-" +
                              name + ".json");
  sc.objective = objective;
  sc.algorithm.reset();
  sc.budget = budget;
  return run_pipeline(sc);
}

TEST(StochasticStrategyFile, ReadBackAndCheckedFromItsText) {
  for (const auto& [w, objective, budget] :
       {std::tuple{"2", synth::Objective::expected, std::optional<std::int64_t>{}},
        std::tuple{"3", synth::Objective::expected, std::optional<std::int64_t>{}},
        std::tuple{"2", synth::Objective::probability, std::optional<std::int64_t>{5}},
        std::tuple{"1", synth::Objective::probability, std::optional<std::int64_t>{8}}}) {
    SCOPED_TRACE(std::string(w) + " " + settings::name(objective));
    const auto r = run(w, objective, budget);
    const nlohmann::json file = nlohmann::json::parse(stochastic_strategy_json(*r).dump());
    EXPECT_EQ(file["format"], kStochasticStrategyFormat);
    const Rational value = r->expected ? r->expected->value() : r->budget_probability->value();
    EXPECT_EQ(file["value_exact"], value.to_string());
    const auto ok = check_stochastic_strategy_file(*r, file);
    EXPECT_TRUE(ok.ok) << ok.message;
    // Probabilities of each position's successors sum to 1.
    for (const auto& pos : file["positions"]) {
      if (pos["successors"].empty()) continue;
      Rational sum;
      for (const auto& s : pos["successors"])
        sum += Rational::parse(s["probability"].get<std::string>(), "p");
      EXPECT_EQ(sum, Rational(1));
    }
    // A claimed value that is not the strategy's is rejected.
    nlohmann::json wrong = file;
    wrong["value_exact"] = (value + Rational(1, 7)).to_string();
    wrong["positions"][0]["value_exact"] = wrong["value_exact"];
    EXPECT_FALSE(check_stochastic_strategy_file(*r, wrong).ok);
    // Another human (P) or a position the product lacks does not fit the run.
    nlohmann::json other_p = file;
    other_p["intervention_probability"] = "1/3";
    EXPECT_FALSE(check_stochastic_strategy_file(*r, other_p).ok);
    nlohmann::json bad_state = file;
    bad_state["positions"][0]["values"][0] = 999;
    const auto bad = check_stochastic_strategy_file(*r, bad_state);
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.message.find("not a state of the product"), std::string::npos) << bad.message;
  }
}

TEST(StochasticStrategyFile, AnotherActionChangesTheValueAndIsCaught) {
  const auto r = run("2", synth::Objective::expected);
  nlohmann::json file = stochastic_strategy_json(*r);
  // Swap the start's action for another enabled one, keeping the claimed values.
  const game::GameGraph& g = r->product->graph;
  const std::uint32_t s0 = g.initial;
  const std::uint32_t chosen = r->expected->strategy[s0];
  int caught = 0;
  for (std::uint32_t c = g.choice_begin[s0]; c < g.choice_begin[s0 + 1]; ++c) {
    if (g.choice_op[c] == g.choice_op[chosen]) continue;
    nlohmann::json other = file;
    other["positions"][0]["action"]["op"] = g.choice_op[c];
    caught += !check_stochastic_strategy_file(*r, other).ok;
  }
  EXPECT_GT(caught, 0);
}

TEST(StochasticRollout, SampledPlayFollowsTheStrategyAndTheModel) {
  const auto r = run("2", synth::Objective::expected);
  const synth::StochasticMdp& m = *r->mdp;
  int finished = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const play::SampledPlay p = play::sample_play(m, &*r->expected, nullptr, seed, 1000);
    finished += p.finished;
    std::uint32_t s = m.initial;
    std::int64_t spent = 0;
    for (const auto& st : p.steps) {
      EXPECT_EQ(st.state, s);
      EXPECT_EQ(st.choice, r->expected->strategy[s]);
      ASSERT_GE(st.outcome, m.out_begin[st.choice]);
      ASSERT_LT(st.outcome, m.out_begin[st.choice + 1]);
      spent += m.choice_cost[st.choice];
      s = m.out_target[st.outcome];
    }
    EXPECT_EQ(p.end, s);
    EXPECT_EQ(p.spent, spent);
  }
  EXPECT_EQ(finished, 50);  // an almost-sure strategy
  // Same seed, same play.
  EXPECT_EQ(play::sample_play(m, &*r->expected, nullptr, 7, 1000).spent,
            play::sample_play(m, &*r->expected, nullptr, 7, 1000).spent);
  // The budget strategy never exceeds its budget.
  const auto b = run("1", synth::Objective::probability, 8);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const play::SampledPlay p =
        play::sample_play(*b->mdp, nullptr, &*b->budget_probability, seed, 1000);
    EXPECT_LE(p.spent, 8);
  }
}

}  // namespace
}  // namespace quasar::io
