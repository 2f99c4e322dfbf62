// Every objective through the strategy contract at the command line: admissible runs on a
// world (rollout, strategy file, play, view, --simulate), regret rollouts that are cut off
// (exit 3, issue 20), `play --max-steps` (exit 3), `view` of a regret strategy file.
#include <gtest/gtest.h>

#include <string>

#include "tests/common/cli_run.hpp"
#include "tests/common/scratch.hpp"

namespace {

using namespace quasar::test;

const std::string kSimple = "examples/iros23/simple_problem.json";  // min budget 12

TEST(StrategyCli, AdmissibleRunRollsOutAndWritesItsStrategy) {
  ScratchDir dir{"strategy-cli"};
  const Result r = run({"solve", src(kSimple), "--objective", "admissible-winning", "--rollout",
                        "random", "--seed", "3", "--strategy-out", dir / "s.json", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["budget"], 15);
  EXPECT_EQ(j["value"], 12);
  ASSERT_TRUE(j.contains("rollout")) << r.out;
  EXPECT_EQ(j["rollout"]["format"], "quasar-rollout/1");
  EXPECT_TRUE(j["rollout"]["reached"].get<bool>());
  EXPECT_LE(j["rollout"]["total_cost"].get<int>(), 15);
  EXPECT_EQ(j["rollout"]["initial"]["cost"], 0);  // the memory, by name
  const auto s = nlohmann::json::parse(read_file(dir / "s.json"));
  EXPECT_EQ(s["format"], "quasar-strategy/1");
  EXPECT_EQ(s["objective"], "admissible-winning");
  EXPECT_TRUE(s["permissive"].get<bool>());
  EXPECT_EQ(s["initial_value"], 12);
  // `view` reads it and shows the memory and the budget.
  const Result v = run({"view", dir / "s.json", "-o", dir / "s.html", "--max-graph", "0"});
  ASSERT_EQ(v.code, 0) << v.err;
  const std::string html = read_file(dir / "s.html");
  EXPECT_NE(html.find("initial value <b>12</b> (budget 15)"), std::string::npos);
  EXPECT_NE(html.find("<th>memory</th>"), std::string::npos);
}

TEST(StrategyCli, BestEffortPlayFromAScript) {
  ScratchDir dir{"strategy-cli"};
  const Result r =
      run({"play", src(kSimple), "--objective", "best-effort", "--budget", "13", "--script",
           src("examples/iros23/answers.txt"), "--record", dir / "p.json"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("least cooperative cost, then lowest operator index"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(cost 0, promise inf, lock 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("task completed after 4 steps: total cost 12"), std::string::npos) << r.out;
  const auto p = nlohmann::json::parse(read_file(dir / "p.json"));
  EXPECT_EQ(p["objective"], "best-effort");
  EXPECT_EQ(p["steps"].back()["after"]["cost"], 12);
}

TEST(StrategyCli, SimulatePerHumanType) {
  const Result r = run({"solve", src("examples/tests/games/minmax-2.json"), "--simulate", "30",
                        "--seed", "5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto sim = json_of(r)["simulation"];
  EXPECT_EQ(sim["format"], "quasar-simulation/1");
  ASSERT_EQ(sim["humans"].size(), 4u);
  std::vector<std::string> names;
  for (const auto& h : sim["humans"]) {
    names.push_back(h["human"]);
    EXPECT_EQ(h["runs"], 30);
    EXPECT_EQ(h["successes"], 30);  // a winning min-max strategy finishes against anyone
    EXPECT_LE(h["mean_cost"].get<double>(), 9.0);
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"adversarial", "cooperative", "random", "epsilon-greedy"}));
  EXPECT_EQ(sim["humans"][0]["mean_cost"], 9.0);
  EXPECT_EQ(sim["humans"][0]["mean_cost_ci95"], 0.0);
  const Result t = run({"solve", src("examples/tests/games/minmax-2.json"), "--simulate", "30"});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("adversarial     success 1.000 ± 0.057, mean cost 9.00 ± 0.00"),
            std::string::npos)
      << t.out;
  const Result bad = run({"solve", src("examples/tests/games/minmax-2.json"), "--rollout",
                          "epsilon-greedy", "--epsilon", "2"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--epsilon"), std::string::npos) << bad.err;
}

// Issue 20: a regret rollout cut off by --max-steps exits 3 like a min-max one (it exited 0).
TEST(StrategyCli, RegretRolloutCutOffExits3) {
  const Result r = run({"solve", src("examples/tests/regret/min-budget-f2.json"), "--objective",
                        "regret", "--rollout", "adversarial", "--max-steps", "1"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("did not finish the task within 1 steps"), std::string::npos) << r.err;
  const Result j = run({"solve", src("examples/tests/regret/min-budget-f2.json"), "--objective",
                        "regret", "--rollout", "adversarial", "--max-steps", "1", "--json"});
  EXPECT_EQ(j.code, 3);
  EXPECT_TRUE(json_of(j)["rollout"]["cut_off"].get<bool>());
  const Result ok = run({"solve", src("examples/tests/regret/min-budget-f2.json"), "--objective",
                         "regret", "--rollout", "adversarial"});
  EXPECT_EQ(ok.code, 0) << ok.err;
}

// Issue 20: `play --max-steps` said "stopped after 1 steps after 1 step" and exited 0.
TEST(StrategyCli, PlayCutOffByMaxStepsExits3) {
  ScratchDir dir{"strategy-cli"};
  const std::string answers = dir.file("a.txt", "1\n1\n1\n1\n1\n1\n1\n1\n1\n1\n");
  const Result r = run(
      {"play", src("examples/tests/games/minmax-2.json"), "--script", answers, "--max-steps", "1"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("play cut off by --max-steps after 1 step: total cost 1"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("stopped after 1 steps after"), std::string::npos) << r.out;
  const Result full = run({"play", src("examples/tests/games/minmax-2.json"), "--script", answers});
  EXPECT_EQ(full.code, 0) << full.out << full.err;
}

// Issue 20: `view` of a regret strategy showed "initial value ∞" and ∞ everywhere.
TEST(StrategyCli, ViewOfARegretStrategyShowsTheMemoryAndTheRegret) {
  ScratchDir dir{"strategy-cli"};
  const Result s = run({"solve", src("examples/tests/regret/min-budget-f2.json"), "--objective",
                        "regret", "--strategy-out", dir / "r.json"});
  ASSERT_EQ(s.code, 0) << s.err;
  const Result v = run({"view", dir / "r.json", "-o", dir / "r.html", "--max-graph", "0"});
  ASSERT_EQ(v.code, 0) << v.err;
  const std::string html = read_file(dir / "r.html");
  EXPECT_NE(html.find("regret <b>7</b> (budget "), std::string::npos);
  EXPECT_EQ(html.find("initial value <b>&infin;"), std::string::npos);
}

}  // namespace
