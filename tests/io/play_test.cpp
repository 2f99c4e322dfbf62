// Rollouts (play) and strategy writers (io) on the reference's game-test problem.
#include "play/play.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "io/report.hpp"
#include "io/strategy_writer.hpp"
#include "play/rollout.hpp"

namespace {

using quasar::play::HumanPolicy;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

/// A rollout of the run's strategy (through the strategy contract).
quasar::play::Play roll(const quasar::io::RunResult& r, HumanPolicy policy, std::uint64_t seed = 0,
                        std::uint32_t max_steps = 1000) {
  return quasar::play::autoplay(*quasar::io::run_strategy(r), policy, seed, max_steps);
}

std::unique_ptr<quasar::io::RunResult> solve(const std::string& file) {
  quasar::io::RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(quasar::io::load_scenario(example(file)), ro);
}

// A deterministic play that comes back to a position would repeat forever: it stops there
// (issue 20: with --max-steps 4e9 it ran until memory was gone). The cooperative strategy
// of coop-2 against the adversarial human: step 9 is back at the position of step 7.
TEST(Rollout, ADeterministicPlayStopsAtItsFirstRepeatedPosition) {
  auto r = solve("tests/games/coop-2.json");
  const auto ro = roll(*r, HumanPolicy::adversarial, 0, 4'000'000'000u);
  EXPECT_FALSE(ro.finished);
  EXPECT_TRUE(ro.cycled);
  ASSERT_EQ(ro.steps.size(), 8u) << ro.end;
  EXPECT_EQ(ro.steps.back().after.game_state, ro.steps[5].after.game_state);
  EXPECT_EQ(ro.steps.back().after.dfa_state, ro.steps[5].after.dfa_state);
  EXPECT_NE(ro.end.find("step 9 is back at the position of step 7"), std::string::npos) << ro.end;
  // Random plays may leave a cycle, so they are not cut there (only by max_steps).
  const auto rnd = roll(*r, HumanPolicy::random, 3, 500);
  EXPECT_FALSE(rnd.cycled);
}

TEST(Rollout, AdversarialCostsTheMinBudgetAndOthersNoMore) {
  auto r = solve("tests/games/minmax-2.json");  // min budget 9
  const auto adv = roll(*r, HumanPolicy::adversarial);
  ASSERT_TRUE(adv.finished) << adv.end;
  // Costs are 1 and values drop by exactly one along an adversarial play of an optimal strategy.
  EXPECT_EQ(adv.steps.back().cost_so_far, 9);
  for (auto p : {HumanPolicy::cooperative, HumanPolicy::pass, HumanPolicy::random}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto ro = roll(*r, p, seed);
      ASSERT_TRUE(ro.finished) << quasar::play::to_string(p) << ": " << ro.end;
      EXPECT_LE(ro.steps.back().cost_so_far, 9);
      for (const auto& s : ro.steps)
        EXPECT_EQ(s.cost_so_far + r->solution->value(
                                      std::span<const std::uint32_t>(
                                          r->game->state_values.data() +
                                              std::size_t(s.after.game_state) * r->game->num_vars,
                                          r->game->num_vars),
                                      s.after.dfa_state) <=
                      9,
                  true);
    }
  }
  // The same seed gives the same random play.
  const auto a = roll(*r, HumanPolicy::random, 7);
  const auto b = roll(*r, HumanPolicy::random, 7);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    EXPECT_EQ(a.steps[i].human_op, b.steps[i].human_op);
  // Pass-always: the human never moves.
  const auto pass = roll(*r, HumanPolicy::pass);
  for (const auto& s : pass.steps) EXPECT_EQ(s.human_op, quasar::game::kNoMove);
  const std::string text = quasar::play::format_rollout(r->arena, *r->game, adv);
  EXPECT_NE(text.find("step 1: [ready(l0) on(b0,else) on(b1,l7)]"), std::string::npos) << text;
  EXPECT_NE(text.find("task completed, total cost 9"), std::string::npos) << text;
}

TEST(Rollout, CooperativeHumanRealisesTheCooperativeValue) {
  auto r = solve("tests/games/coop-3.json");  // cooperative value 10
  const auto ro = roll(*r, HumanPolicy::cooperative);
  ASSERT_TRUE(ro.finished) << ro.end;
  EXPECT_EQ(ro.steps.back().cost_so_far, 10);
}

TEST(Rollout, LosingGameStopsAtOnce) {
  auto r = solve("tests/games/minmax-1.json");
  const auto ro = roll(*r, HumanPolicy::adversarial);
  EXPECT_FALSE(ro.finished);
  EXPECT_TRUE(ro.steps.empty());
}

TEST(Writers, StrategyJsonAndDot) {
  auto r = solve("tests/games/minmax-4.json");  // min budget 4
  const auto strategy = quasar::io::run_strategy(*r);
  const auto out = quasar::play::strategy_outcome(*strategy);
  ASSERT_FALSE(out.nodes.empty());
  EXPECT_FALSE(out.truncated);
  const auto j = quasar::io::strategy_json(r->arena, *r->game, out, *strategy);
  EXPECT_EQ(j["initial_value"], 4);
  EXPECT_EQ(j["objective"], "minmax");
  const auto& s0 = j["states"][0];
  EXPECT_EQ(s0["value"], 4);
  EXPECT_TRUE(s0["action"].is_object());
  EXPECT_FALSE(s0["action"]["name"].get<std::string>().empty());
  EXPECT_TRUE(s0["action"]["args"].is_array());
  // Variable assignments by name, values named by their atoms.
  bool saw_b1 = false;
  for (auto it = s0["vars"].begin(); it != s0["vars"].end(); ++it)
    if (it.value() == "on(b1,l7)") saw_b1 = true;
  EXPECT_TRUE(saw_b1) << s0.dump();
  // Every non-accepting state of the outcome has an action; some state is accepting.
  bool acc = false;
  for (const auto& s : j["states"]) {
    if (s["accepting"].get<bool>()) {
      acc = true;
      EXPECT_EQ(s["value"], 0);
    } else {
      EXPECT_TRUE(s["action"].is_object()) << s.dump();
    }
  }
  EXPECT_TRUE(acc);
  const std::string dot = quasar::io::strategy_dot(r->arena, *r->game, out, *strategy);
  EXPECT_EQ(dot.rfind("digraph strategy {", 0), 0u);
  EXPECT_NE(dot.find("n0 -> n"), std::string::npos);
  EXPECT_THROW(quasar::io::strategy_dot(r->arena, *r->game, out, *strategy, 1), quasar::Error);
}

// One writer for every strategy: a regret strategy file carries u, b, its regret values and
// the best alternatives, and the viewer's graph of it shows them (issue 20: it showed
// "value inf" everywhere).
TEST(Writers, RegretStrategyThroughTheContract) {
  auto sc = quasar::io::load_scenario(example("tests/regret/min-budget-f2.json"));
  sc.objective = quasar::synth::Objective::regret;
  quasar::io::RunOptions ro;
  ro.verify = false;
  auto r = quasar::io::run_pipeline(sc, ro);
  const auto strategy = quasar::io::run_strategy(*r);
  const auto out = quasar::play::strategy_outcome(*strategy);
  const auto j = quasar::io::strategy_json(r->arena, *r->game, out, *strategy);
  EXPECT_EQ(j["format"], "quasar-regret-strategy/1");
  EXPECT_EQ(j["regret"], 7);
  EXPECT_EQ(j["budget"], r->regret->report().budget);
  EXPECT_FALSE(j.contains("initial_value"));
  const auto& s0 = j["states"][0];
  EXPECT_EQ(s0["u"], 0);
  EXPECT_TRUE(s0["b"].is_null());
  EXPECT_EQ(s0["regret"], 7);
  EXPECT_TRUE(s0.contains("best_alternative"));
  EXPECT_FALSE(s0.contains("value"));
  const std::string dot = quasar::io::strategy_json_dot(j);
  EXPECT_NE(dot.find("dfa 0, u 0, b inf, regret 7"), std::string::npos) << dot.substr(0, 600);
  EXPECT_EQ(dot.find("value inf"), std::string::npos);
  // The library's own DOT says the same.
  const std::string dot2 = quasar::io::strategy_dot(r->arena, *r->game, out, *strategy);
  EXPECT_NE(dot2.find("dfa 0, u 0, b inf, regret 7"), std::string::npos);
  EXPECT_EQ(dot2.rfind("digraph regret_strategy {", 0), 0u);
}

TEST(Writers, AtomicWrite) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("quasar-io-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "s.json").string();
  quasar::io::write_file_atomic(path, "hello\n");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "hello\n");
  std::size_t n = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++n;
  EXPECT_EQ(n, 1u);  // no temporary left behind
  EXPECT_THROW(quasar::io::write_file_atomic((dir / "missing" / "x.json").string(), "x"),
               quasar::Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
