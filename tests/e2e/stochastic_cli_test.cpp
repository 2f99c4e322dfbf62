// `quasar solve --objective expected | probability` and `quasar export --human-model
// stochastic` as a user runs them: exit codes, the JSON keys of docs/formats.md, the
// sampled plays, the exported files, and errors that name the option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/common/cli_run.hpp"

using namespace quasar::test;
namespace fs = std::filesystem;

namespace {

const std::string kWorld = src("examples/tests/games/minmax-2.json");

TEST(StochasticCli, ExpectedJsonVerifiedAndSimulated) {
  const Result r = run({"solve", kWorld, "--objective", "expected", "--intervention-probability",
                        "0.5", "--verify", "--simulate", "2000", "--seed", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["format"], "quasar-stochastic-result/1");
  EXPECT_EQ(j["value_exact"], "6");
  EXPECT_EQ(j["probability"], 1);
  EXPECT_EQ(j["precision"], 0);
  EXPECT_EQ(j["human_model"]["intervention_probability"], "1/2");
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["simulation"]["plays"], 2000);
  EXPECT_EQ(j["simulation"]["successes"], 2000);
  const double lo = j["simulation"]["energy_ci95"][0], hi = j["simulation"]["energy_ci95"][1];
  EXPECT_LT(lo, hi);
  EXPECT_NEAR(j["simulation"]["mean_energy"].get<double>(), 6.0, 0.5);
}

TEST(StochasticCli, ProbabilityWithinABudget) {
  const Result r = run({"solve", kWorld, "--objective", "probability", "--budget", "8",
                        "--intervention-probability", "1/2", "--verify", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["budget"], 8);
  EXPECT_EQ(j["verified"], true);
  EXPECT_GT(j["value"].get<double>(), 0.0);
  EXPECT_LT(j["value"].get<double>(), 1.0);  // the min budget is 9
  // Budget 0: no finish is possible: probability 0, exit 2.
  const Result zero = run({"solve", kWorld, "--objective", "probability", "--budget", "0"});
  EXPECT_EQ(zero.code, 2) << zero.err;
}

TEST(StochasticCli, StrategyFileRolloutAndSymbolicEngine) {
  const fs::path dir =
      fs::temp_directory_path() / ("quasar-stoch-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "s.json").string();
  const Result r = run({"solve", kWorld, "--objective", "probability", "--budget", "8", "--verify",
                        "--strategy-out", out, "--rollout", "sampled", "--seed", "5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  ASSERT_EQ(j["strategy_file_checks"].size(), 1U);
  EXPECT_EQ(j["strategy_file_checks"][0]["ok"], true) << j["strategy_file_checks"].dump();
  EXPECT_EQ(j["rollout"]["human"], "sampled");
  EXPECT_LE(j["rollout"]["energy"].get<int>(), 8);
  for (const auto& st : j["rollout"]["steps"]) EXPECT_TRUE(st.contains("probability"));
  std::ifstream in(out);
  const auto file = nlohmann::json::parse(in);
  EXPECT_EQ(file["format"], "quasar-stochastic-strategy/1");
  EXPECT_EQ(file["positions"][0]["spent"], 0);  // the energy spent is the memory
  // The symbolic engine: the same exact value, its ADD bound below it.
  const Result e = run(
      {"solve", kWorld, "--objective", "expected", "--engine", "symbolic", "--verify", "--json"});
  ASSERT_EQ(e.code, 0) << e.err;
  const auto ej = json_of(e);
  EXPECT_EQ(ej["value_exact"], "6");
  EXPECT_EQ(ej["engine"], "symbolic");
  EXPECT_LE(ej["symbolic"]["lower_bound"].get<double>(), 6.0);
  EXPECT_EQ(ej["symbolic"]["proposal_optimal"], true);
  // DOT strategies and --rollout sampled without the stochastic human are errors.
  Result bad =
      run({"solve", kWorld, "--objective", "expected", "--strategy-out", (dir / "s.dot").string()});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("JSON strategy files only"), std::string::npos) << bad.err;
  bad = run({"solve", kWorld, "--objective", "minmax", "--rollout", "sampled"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--rollout sampled"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

TEST(StochasticCli, ErrorsNameTheOption) {
  Result r = run({"solve", kWorld, "--objective", "expected", "--intervention-probability", "2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--intervention-probability"), std::string::npos) << r.err;
  r = run({"solve", kWorld, "--objective", "expected", "--human-weight", "human-fly=2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("human-fly"), std::string::npos) << r.err;
  r = run({"solve", kWorld, "--objective", "expected", "--rollout", "random"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--rollout"), std::string::npos) << r.err;
  r = run({"export", kWorld, "--format", "prism-explicit"});
  EXPECT_EQ(r.code, 1);
}

TEST(StochasticCli, ExportWritesTheMdpAndTheExplicitFiles) {
  const fs::path dir = fs::temp_directory_path() / ("quasar-stoch-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Result r = run({"export", kWorld, "--human-model", "stochastic", "--budget", "9", "--out",
                  (dir / "m.prism").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir / "m.prism");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\nmdp\n"), std::string::npos);
  EXPECT_NE(text.str().find("e : [0..9] init 0;"), std::string::npos);
  r = run({"export", kWorld, "--human-model", "stochastic", "--format", "prism-explicit", "--out",
           (dir / "explicit").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"model.tra", "model.trew", "model.sta", "model.lab"})
    EXPECT_TRUE(fs::exists(dir / "explicit" / f)) << f;
  fs::remove_all(dir);
}

}  // namespace
