// `quasar game` end to end: JSON keys and counts, the shipped default domains, every
// reference problem, and the error cases (exit code 1, the message names the file position
// or the option). Runs the built binary (QUASAR_BINARY); skipped when it was not built.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/cli_run.hpp"

namespace {

const std::string kBinary = QUASAR_BINARY;
const std::string kPddl = std::string(QUASAR_SHARED_DIR) + "/reference/pddl/";

/// `quasar game ARGS` (ARGS is shell text); `merge_stderr` appends stderr to the output.
quasar::test::Result run(const std::string& args, bool merge_stderr = false) {
  quasar::test::Result r = quasar::test::run_line("game " + args);
  if (merge_stderr) r.out += r.err;
  return r;
}

class GameCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kBinary)) GTEST_SKIP() << "quasar binary not built: " << kBinary;
  }
};

TEST_F(GameCli, JsonKeysAndCounts) {
  quasar::test::Result r = run(
      "--problem " + kPddl +
      "tests/test_quantitative_games/problem.pddl --task 'F(p01 & XF(p17))' --alias-pij --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["edges"], 340);
  EXPECT_EQ(j["states"], 107);
  EXPECT_TRUE(j["robot_operators"].is_number());
  EXPECT_TRUE(j["human_operators"].is_number());
  ASSERT_TRUE(j["variables"].is_array());
  ASSERT_EQ(j["variables"].size(), 3u);  // robot configuration + one per box
  EXPECT_EQ(j["variables"][1]["name"], "on(b0,*)");
  EXPECT_TRUE(j["variables"][0]["size"].is_number());
  ASSERT_TRUE(j["product"].is_object());
  for (const char* k : {"states", "edges", "accepting"})
    EXPECT_TRUE(j["product"][k].is_number()) << k;
  EXPECT_GT(j["product"]["accepting"].get<int>(), 0);
  EXPECT_TRUE(j["time_s"].is_object());
  // Quoted atoms and --alias give the same product.
  quasar::test::Result q =
      run("--problem " + kPddl +
          "tests/test_quantitative_games/problem.pddl --task 'F(\"on(b0,l1)\" & XF(goal))' "
          "--alias goal='on(b1,l7)' --json");
  ASSERT_EQ(q.code, 0) << q.out;
  EXPECT_EQ(nlohmann::json::parse(q.out)["product"], j["product"]);
}

TEST_F(GameCli, TurnModelsAndDefaults) {
  // --turns alternating picks the shipped alternating domain by default.
  quasar::test::Result r =
      run("--problem " + kPddl +
          "tests/test_bnd_human_games/problem_arch.pddl --turns alternating --human-bound 3 "
          "--fact 'support(l0)' --fact 'support(l1)' --fact 'top(l2)' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["edges"], 28701);
  EXPECT_EQ(j["variables"].back()["size"], 4);  // the counter k in 0..3
  quasar::test::Result a = run("--problem " + kPddl +
                               "tests/test_quantitative_games/problem_arch2.pddl "
                               "--fact 'support(l0)' --fact 'support(l1)' --fact 'top(l2)' --json");
  ASSERT_EQ(a.code, 0);
  EXPECT_EQ(nlohmann::json::parse(a.out)["edges"], 10188);
  quasar::test::Result t =
      run("--problem " + kPddl + "tests/test_quantitative_games/problem.pddl");  // text output
  ASSERT_EQ(t.code, 0);
  EXPECT_NE(t.out.find("edges             340"), std::string::npos) << t.out;
}

TEST_F(GameCli, EveryReferenceProblem) {
  // The larger IROS instances (1.9 M to 61 M edges) are exercised by bench/game, not here.
  const std::vector<std::string> skip = {"varying_boxes/p03", "varying_boxes/p04",
                                         "varying_locs/p06",  "varying_locs/p07",
                                         "varying_locs/p08",  "varying_locs/p09"};
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kPddl)) {
    const std::string p = e.path().string();
    if (e.path().extension() != ".pddl" || e.path().filename() == "domain.pddl") continue;
    bool big = false;
    for (const auto& s : skip) big |= p.find(s) != std::string::npos;
    if (big) continue;
    SCOPED_TRACE(p);
    quasar::test::Result r = run("--problem " + p + " --json");
    EXPECT_EQ(r.code, 0);
    if (r.code == 0) {
      EXPECT_GT(nlohmann::json::parse(r.out)["edges"].get<long>(), 0);
    }
    ++n;
  }
  EXPECT_GE(n, 20);
}

TEST_F(GameCli, Errors) {
  const std::string problem = kPddl + "tests/test_quantitative_games/problem.pddl";
  // Unknown atomic proposition: names the closest atoms.
  quasar::test::Result r = run("--problem " + problem + " --task 'F(\"on(b0,l9)\")'", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("on(b0,l9)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closest"), std::string::npos) << r.out;
  // Bad PDDL: file:line:column.
  const std::string bad = ::testing::TempDir() + "quasar_bad_problem.pddl";
  {
    FILE* f = std::fopen(bad.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "(define (problem p) (:domain franka-hri)\n (:objects l0 - box_loc b0 - boxx)\n (:init "
        "(ready l0) (on b0 l0)))\n",
        f);
    std::fclose(f);
  }
  r = run("--problem " + bad, true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("quasar_bad_problem.pddl:2:"), std::string::npos) << r.out;
  // Options: unknown turn model, alternating without a bound, --weight where nothing is
  // weighted, a malformed alias, a missing problem file.
  r = run("--problem " + problem + " --turns simultaneous", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("simultaneous"), std::string::npos) << r.out;
  r = run("--problem " + problem + " --turns alternating", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("--human-bound"), std::string::npos) << r.out;
  r = run("--domain " + kPddl + "iros23/domain.pddl --problem " + problem + " --weight 2", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("--weight"), std::string::npos) << r.out;
  r = run("--problem " + problem + " --task 'F(x)' --alias x", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("NAME=ATOM"), std::string::npos) << r.out;
  r = run("--problem /no/such/file.pddl", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("/no/such/file.pddl"), std::string::npos) << r.out;
  r = run("--problem " + problem + " --fact 'top(l99)'", true);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("l99"), std::string::npos) << r.out;
}

}  // namespace
