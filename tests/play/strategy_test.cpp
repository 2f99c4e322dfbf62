// The strategy contract (synth/strategy.hpp) played: admissible strategies through the same
// rollout, outcome and writers as min-max and regret ones; the humans of a rollout
// (ε-greedy included) and --simulate's statistics.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.hpp"
#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "io/strategy_writer.hpp"
#include "play/play.hpp"
#include "play/rollout.hpp"

namespace {

using quasar::play::HumanPolicy;
using quasar::play::Play;
using quasar::synth::Objective;

std::unique_ptr<quasar::io::RunResult> solve(const std::string& file, Objective objective,
                                             std::optional<std::int64_t> budget = std::nullopt) {
  auto sc = quasar::io::load_scenario(std::string(QUASAR_SOURCE_DIR) + "/examples/" + file);
  sc.objective = objective;
  sc.budget = budget;
  quasar::io::RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(sc, ro);
}

// simple_problem (weight 3): min budget 12, B = ceil(1.25 x 12) = 15. Against every human an
// admissible-winning robot finishes within B, and each of its moves is one it allows; the
// memory's cost word is the cost so far.
TEST(AdmissiblePlay, AdmissibleWinningFinishesWithinTheBudgetAgainstEveryHuman) {
  auto r = solve("iros23/simple_problem.json", Objective::admissible_winning);
  ASSERT_TRUE(r->admissible);
  ASSERT_EQ(r->admissible->budget, 15);
  ASSERT_EQ(r->admissible->value, 12);
  EXPECT_TRUE(r->playable());
  const auto strategy = quasar::io::run_strategy(*r);
  EXPECT_TRUE(strategy->permissive());
  EXPECT_EQ(strategy->objective(), Objective::admissible_winning);
  EXPECT_EQ(strategy->value(strategy->initial()), 12);
  for (auto h : {HumanPolicy::adversarial, HumanPolicy::cooperative, HumanPolicy::pass,
                 HumanPolicy::random, HumanPolicy::epsilon_greedy})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Play p = quasar::play::autoplay(*strategy, h, seed);
      ASSERT_TRUE(p.finished) << quasar::play::to_string(h) << ": " << p.end;
      EXPECT_FALSE(p.over_budget);
      EXPECT_LE(p.total_cost(), 15);
      EXPECT_EQ(p.memory, (std::vector<std::string>{"cost", "promise", "lock"}));
      for (const auto& s : p.steps) {
        EXPECT_NE(std::find(s.optimal.begin(), s.optimal.end(), s.robot_op), s.optimal.end());
        EXPECT_EQ(s.after.memory.word[0], s.cost_so_far);
        EXPECT_GE(s.after.memory.word[3], 0);  // inside the permissive strategy
      }
    }
  // Its worst case is its adversarial value.
  EXPECT_EQ(quasar::play::autoplay(*strategy, HumanPolicy::adversarial).total_cost(), 12);
}

// The strategy file of an admissible run: one path with min-max and regret files, the
// memory words by name, "permissive" and the budget.
TEST(AdmissiblePlay, StrategyFileCarriesTheMemory) {
  auto r = solve("iros23/simple_problem.json", Objective::admissible);
  const auto strategy = quasar::io::run_strategy(*r);
  const auto out = quasar::play::strategy_outcome(*strategy);
  ASSERT_GT(out.nodes.size(), 1u);
  const auto j = quasar::io::strategy_json(r->arena, *r->game, out, *strategy);
  EXPECT_EQ(j["format"], "quasar-strategy/1");
  EXPECT_EQ(j["objective"], "admissible");
  EXPECT_EQ(j["budget"], 15);
  EXPECT_EQ(j["initial_value"], 12);
  EXPECT_TRUE(j["permissive"].get<bool>());
  EXPECT_EQ(j["tie_break"], "least cooperative cost, then lowest operator index");
  const auto& s0 = j["states"][0];
  EXPECT_EQ(s0["cost"], 0);
  EXPECT_TRUE(s0["promise"].is_null());
  EXPECT_EQ(s0["lock"], 0);
  EXPECT_FALSE(s0["optimal"].empty());
  const std::string dot = quasar::io::strategy_dot(r->arena, *r->game, out, *strategy);
  EXPECT_NE(dot.find("dfa 0, cost 0, promise inf, lock 0, value 12"), std::string::npos) << dot;
}

// Below the cooperative value every play is a loss: the admissible strategy still plays
// (everything is equally bad), and a play that completes the task past B is reported so.
TEST(AdmissiblePlay, PastTheBudgetIsALoss) {
  auto r = solve("iros23/simple_problem.json", Objective::admissible, 10);
  ASSERT_FALSE(r->admissible->value);
  EXPECT_FALSE(r->winning());
  EXPECT_TRUE(r->playable());
  const auto strategy = quasar::io::run_strategy(*r);
  const Play p = quasar::play::autoplay(*strategy, HumanPolicy::pass);
  EXPECT_TRUE(p.finished);
  EXPECT_TRUE(p.over_budget);
  EXPECT_EQ(p.total_cost(), 12);
  EXPECT_NE(p.end.find("past the budget 10"), std::string::npos) << p.end;
  const auto sim = quasar::play::simulate(*strategy, HumanPolicy::random, 20, 5);
  EXPECT_EQ(sim.successes, 0u);
  EXPECT_EQ(sim.success_rate, 0.0);
  EXPECT_FALSE(sim.mean_cost);
}

TEST(Humans, EpsilonGreedy) {
  auto r = solve("tests/games/minmax-2.json", Objective::minmax);
  const auto strategy = quasar::io::run_strategy(*r);
  // ε = 0 is the cooperative human; it is then deterministic.
  const Play coop = quasar::play::autoplay(*strategy, HumanPolicy::cooperative);
  const Play eps0 = quasar::play::autoplay(*strategy, HumanPolicy::epsilon_greedy, 9, 1000, 0.0);
  ASSERT_EQ(coop.steps.size(), eps0.steps.size());
  for (std::size_t i = 0; i < coop.steps.size(); ++i)
    EXPECT_EQ(coop.steps[i].human_op, eps0.steps[i].human_op);
  EXPECT_TRUE(quasar::play::make_human(HumanPolicy::epsilon_greedy, 0, 0.0)->deterministic());
  EXPECT_FALSE(quasar::play::make_human(HumanPolicy::epsilon_greedy, 0, 0.5)->deterministic());
  // ε = 1 answers at random: over seeds it plays some human move the cooperative one never does.
  bool differs = false;
  for (std::uint64_t seed = 0; seed < 20 && !differs; ++seed) {
    const Play e = quasar::play::autoplay(*strategy, HumanPolicy::epsilon_greedy, seed, 1000, 1.0);
    differs = e.steps.size() != coop.steps.size();
    for (std::size_t i = 0; !differs && i < e.steps.size(); ++i)
      differs = e.steps[i].human_op != coop.steps[i].human_op;
  }
  EXPECT_TRUE(differs);
  EXPECT_THROW(quasar::play::make_human(HumanPolicy::epsilon_greedy, 0, 1.5), quasar::Error);
  EXPECT_THROW(quasar::play::make_human(HumanPolicy::epsilon_greedy, 0, -0.1), quasar::Error);
  EXPECT_EQ(quasar::play::parse_policy("epsilon-greedy"), HumanPolicy::epsilon_greedy);
}

// minmax-2: min budget 9, unit costs. A winning min-max strategy finishes against every
// human; the adversarial human makes it pay exactly 9, so its mean is 9 with no spread.
TEST(Simulate, StatisticsPerHumanType) {
  auto r = solve("tests/games/minmax-2.json", Objective::minmax);
  const auto strategy = quasar::io::run_strategy(*r);
  const auto adv = quasar::play::simulate(*strategy, HumanPolicy::adversarial, 50);
  EXPECT_EQ(adv.runs, 50u);
  EXPECT_EQ(adv.successes, 50u);
  EXPECT_EQ(adv.success_rate, 1.0);
  ASSERT_TRUE(adv.mean_cost);
  EXPECT_EQ(*adv.mean_cost, 9.0);
  EXPECT_EQ(*adv.mean_cost_ci95, 0.0);
  // Wilson half-width at p = 1, n = 50: z/(1 + z²/n) · z/(2n) = 0.035675...
  EXPECT_NEAR(adv.success_rate_ci95, 0.035675, 1e-5);
  const auto rnd = quasar::play::simulate(*strategy, HumanPolicy::random, 200, 7);
  EXPECT_EQ(rnd.successes, 200u);
  ASSERT_TRUE(rnd.mean_cost);
  EXPECT_LE(*rnd.mean_cost, 9.0);
  EXPECT_GT(*rnd.mean_cost, 0.0);
  // The mean is the mean of the plays seeded 7 .. 206.
  double sum = 0;
  for (std::uint64_t i = 0; i < 200; ++i)
    sum += double(quasar::play::autoplay(*strategy, HumanPolicy::random, 7 + i).total_cost());
  EXPECT_DOUBLE_EQ(*rnd.mean_cost, sum / 200);
}

// A human interface of one's own (what the stochastic human implements): always the last
// response.
class LastResponse final : public quasar::play::Human {
 public:
  std::size_t respond(const quasar::play::Position&, std::uint32_t,
                      std::span<const quasar::play::HumanOption> r) override {
    ++calls;
    return r.size() - 1;
  }
  bool deterministic() const override { return true; }
  int calls = 0;
};

TEST(Humans, ACustomHumanAnswersEveryTurn) {
  auto r = solve("tests/regret/min-budget-f2.json", Objective::regret);
  const auto strategy = quasar::io::run_strategy(*r);
  LastResponse h;
  const Play p = quasar::play::autoplay(*strategy, h);
  ASSERT_TRUE(p.finished) << p.end;
  EXPECT_EQ(h.calls, int(p.steps.size()));
  EXPECT_LE(*p.play_regret(), 7);  // the strategy's regret bounds every play
}

}  // namespace
