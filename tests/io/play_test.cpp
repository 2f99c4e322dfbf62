// Rollouts (play) and strategy writers (io) on the reference's game-test problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/pipeline.hpp"
#include "io/strategy_writer.hpp"
#include "play/rollout.hpp"

namespace {

using quasar::play::HumanPolicy;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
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
  const auto ro = quasar::play::rollout(*r->game, r->dfa_view, *r->solution,
                                        HumanPolicy::adversarial, 0, 4'000'000'000u);
  EXPECT_FALSE(ro.reached);
  EXPECT_TRUE(ro.cycled);
  ASSERT_EQ(ro.steps.size(), 8u) << ro.end;
  EXPECT_EQ(ro.steps.back().after.game_state, ro.steps[5].after.game_state);
  EXPECT_EQ(ro.steps.back().after.dfa_state, ro.steps[5].after.dfa_state);
  EXPECT_NE(ro.end.find("step 9 is back at the position of step 7"), std::string::npos) << ro.end;
  // Random plays may leave a cycle, so they are not cut there (only by max_steps).
  const auto rnd =
      quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::random, 3, 500);
  EXPECT_FALSE(rnd.cycled);
}

TEST(Rollout, AdversarialCostsTheMinBudgetAndOthersNoMore) {
  auto r = solve("tests/games/minmax-2.json");  // min budget 9
  const auto adv =
      quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::adversarial);
  ASSERT_TRUE(adv.reached) << adv.end;
  // Costs are 1 and values drop by exactly one along an adversarial play of an optimal strategy.
  EXPECT_EQ(adv.steps.back().cost_so_far, 9);
  for (auto p : {HumanPolicy::cooperative, HumanPolicy::pass, HumanPolicy::random}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto ro = quasar::play::rollout(*r->game, r->dfa_view, *r->solution, p, seed);
      ASSERT_TRUE(ro.reached) << quasar::play::to_string(p) << ": " << ro.end;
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
  const auto a = quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::random, 7);
  const auto b = quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::random, 7);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    EXPECT_EQ(a.steps[i].human_op, b.steps[i].human_op);
  // Pass-always: the human never moves.
  const auto pass = quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::pass);
  for (const auto& s : pass.steps) EXPECT_EQ(s.human_op, quasar::game::kNoMove);
  const std::string text = quasar::play::format_rollout(r->arena, *r->game, adv);
  EXPECT_NE(text.find("step 1: [ready(l0) on(b0,else) on(b1,l7)]"), std::string::npos) << text;
  EXPECT_NE(text.find("task completed, total cost 9"), std::string::npos) << text;
}

TEST(Rollout, CooperativeHumanRealisesTheCooperativeValue) {
  auto r = solve("tests/games/coop-3.json");  // cooperative value 10
  const auto ro =
      quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::cooperative);
  ASSERT_TRUE(ro.reached) << ro.end;
  EXPECT_EQ(ro.steps.back().cost_so_far, 10);
}

TEST(Rollout, LosingGameStopsAtOnce) {
  auto r = solve("tests/games/minmax-1.json");
  const auto ro =
      quasar::play::rollout(*r->game, r->dfa_view, *r->solution, HumanPolicy::adversarial);
  EXPECT_FALSE(ro.reached);
  EXPECT_TRUE(ro.steps.empty());
}

TEST(Writers, StrategyJsonAndDot) {
  auto r = solve("tests/games/minmax-4.json");  // min budget 4
  const auto out = quasar::play::strategy_outcome(*r->game, r->dfa_view, *r->solution);
  ASSERT_FALSE(out.nodes.empty());
  EXPECT_FALSE(out.truncated);
  const auto j = quasar::io::strategy_json(r->arena, *r->game, out, r->scenario.objective);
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
  const std::string dot = quasar::io::strategy_dot(r->arena, *r->game, out);
  EXPECT_EQ(dot.rfind("digraph strategy {", 0), 0u);
  EXPECT_NE(dot.find("n0 -> n"), std::string::npos);
  EXPECT_THROW(quasar::io::strategy_dot(r->arena, *r->game, out, 1), quasar::Error);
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
