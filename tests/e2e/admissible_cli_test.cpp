// `quasar solve GAME.json` (quasar-game/1) for every objective, the admissible objectives'
// JSON keys, and clear errors for bad game files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/common/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using namespace quasar::test;

const std::string kToys = std::string(QUASAR_SHARED_DIR) + "/reference/admissible/";

TEST(AdmissibleCli, GameFileMinmaxAndCoop) {
  const Result mm = run({"solve", kToys + "example-1.json", "--json"});
  EXPECT_EQ(mm.code, 0) << mm.err;
  EXPECT_EQ(json_of(mm)["value"], 10);
  EXPECT_EQ(json_of(mm)["states"]["v4"]["value"], 9);
  EXPECT_EQ(json_of(mm)["states"]["v2"]["value"], nullptr);  // the human can loop v2-v3
  const Result co = run({"solve", kToys + "example-1.json", "--objective", "coop", "--json"});
  EXPECT_EQ(co.code, 0) << co.err;
  EXPECT_EQ(json_of(co)["value"], 1);
  const Result lost = run({"solve", kToys + "best-effort-four-state.json", "--json"});
  EXPECT_EQ(lost.code, 2);
  EXPECT_TRUE(json_of(lost)["value"].is_null());
}

TEST(AdmissibleCli, AdmissibleJsonKeys) {
  const Result r = run({"solve", kToys + "example-1.json", "--objective", "admissible", "--budget",
                        "10", "--json", "--verify"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  for (const char* k : {"value", "coop_value", "budget", "admissible", "admissible_by_state",
                        "graph_of_utility", "iterations", "verified"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["format"], "quasar-admissible-result/1");
  EXPECT_EQ(j["value"], 10);
  EXPECT_EQ(j["coop_value"], 1);
  EXPECT_EQ(j["budget"], 10);
  EXPECT_EQ(j["admissible_by_state"]["v0"], nlohmann::json({"v1", "v2"}));
  EXPECT_EQ(j["admissible_by_state"]["v4"], nlohmann::json({"v7"}));  // v5 is dominated
  EXPECT_EQ(j["admissible"]["positions"], j["admissible"]["list"].size());
  EXPECT_EQ(j["verified"], true);
  const Result w = run({"solve", kToys + "example-1.json", "--objective", "admissible-winning",
                        "--budget", "10", "--json"});
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_EQ(json_of(w)["admissible_by_state"]["v0"], nlohmann::json({"v1"}));
}

TEST(AdmissibleCli, BudgetFromRegFactorAndNoWinningStrategy) {
  const Result r = run({"solve", kToys + "example-1.json", "--objective", "admissible", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_of(r)["budget"], 13);  // ceil(1.25 x 10)
  const Result w = run({"solve", kToys + "best-effort-four-state.json", "--objective",
                        "admissible-winning", "--budget", "5", "--json"});
  EXPECT_EQ(w.code, 2);
  EXPECT_EQ(json_of(w)["exists"], false);
  const Result f =
      run({"solve", kToys + "best-effort-four-state.json", "--objective", "admissible"});
  EXPECT_EQ(f.code, 1);
  EXPECT_NE(f.err.find("give --budget"), std::string::npos) << f.err;
}

TEST(AdmissibleCli, BestEffortOnToyGame) {
  // s0 -> s1 (the human may return or strand the robot) or s3 (the human may finish).
  const Result r = run({"solve", kToys + "best-effort-four-state.json", "--objective",
                        "best-effort", "--budget", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_of(r)["admissible_by_state"]["s0"], nlohmann::json({"s3"}));
}

TEST(AdmissibleCli, PddlWorld) {
  const Result r = run({"solve", src("examples/iros23/simple_problem.json"), "--objective",
                        "admissible", "--json", "--verify"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["value"], 12);
  EXPECT_EQ(j["budget"], 15);
  EXPECT_EQ(j["verified"], true);
  // The symbolic engine (row admissible-symbolic): the same strategy, certified.
  const Result s = run({"solve", src("examples/iros23/simple_problem.json"), "--objective",
                        "admissible", "--engine", "symbolic", "--json", "--verify"});
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(json_of(s)["value"], 12);
  EXPECT_EQ(json_of(s)["admissible"], j["admissible"]);
  EXPECT_EQ(json_of(s)["verified"], true);
}

// --ranking refined: budget-free, regions per reachable state, certified; the wrong
// objective or a budget is a usage error.
TEST(AdmissibleCli, RefinedRanking) {
  const Result r = run({"solve", kToys + "example-2.json", "--objective", "admissible", "--ranking",
                        "refined", "--json", "--verify"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["ranking"], "refined");
  EXPECT_TRUE(j["budget"].is_null());
  EXPECT_TRUE(j["value"].is_null());  // the human can loop v0 - v2 forever
  EXPECT_EQ(j["coop_value"], 2);
  EXPECT_EQ(j["regions"],
            nlohmann::json({{"winning", 10}, {"safe", 5}, {"hopeful", 0}, {"losing", 0}}));
  EXPECT_EQ(j["admissible_by_state"]["v0"], nlohmann::json({"v1", "v2"}));
  EXPECT_EQ(j["admissible_by_state"]["v3"], nlohmann::json({"v5"}));
  EXPECT_EQ(j["admissible"]["list"][0]["region"], "safe");
  EXPECT_EQ(j["verified"], true);
  const Result h = run({"solve", kToys + "best-effort-eight-state.json", "--objective",
                        "admissible", "--ranking", "refined", "--json"});
  ASSERT_EQ(h.code, 0) << h.err;
  EXPECT_EQ(json_of(h)["admissible_by_state"]["s0"], nlohmann::json({"s2"}));
  EXPECT_EQ(json_of(h)["regions"]["hopeful"], 2);
  const Result w = run({"solve", src("examples/iros23/simple_problem.json"), "--objective",
                        "admissible", "--ranking", "refined", "--json", "--verify"});
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_EQ(json_of(w)["value"], 12);
  EXPECT_EQ(json_of(w)["verified"], true);
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--objective", "best-effort", "--ranking", "refined"},
        {"--objective", "admissible", "--ranking", "refined", "--budget", "4"},
        {"--objective", "admissible", "--ranking", "sorted"}}) {
    std::vector<std::string> args{"solve", kToys + "example-2.json"};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result e = run(args);
    EXPECT_EQ(e.code, 1) << bad[1];
    EXPECT_NE(e.err.find("--ranking"), std::string::npos) << e.err;
  }
}

std::string write_game(const std::string& name, const std::string& text) {
  const auto path = fs::temp_directory_path() / ("quasar-game-" + name + ".json");
  std::ofstream(path) << text;
  return path.string();
}

TEST(AdmissibleCli, BadGameFilesNameTheKey) {
  const std::string states =
      R"("states": [{"name": "a", "player": "eve", "init": true}, {"name": "t", "player": "eve", "accepting": true}])";
  struct Case {
    const char* name;
    std::string text;
    const char* expect;
  } cases[] = {
      {"unknown", "{" + states + R"(, "edges": [{"src": "a", "dst": "x", "weight": 1}]})",
       "edges[0].dst: unknown state 'x'"},
      {"negative", "{" + states + R"(, "edges": [{"src": "a", "dst": "t", "weight": -1}]})",
       "edges[0].weight: must be >= 0"},
      {"fraction", "{" + states + R"(, "edges": [{"src": "a", "dst": "t", "weight": 1.5}]})",
       "edges[0].weight: must be an integer"},
      {"duplicate",
       R"({"states": [{"name": "a", "player": "eve", "init": true}, {"name": "a", "player": "adam"}], "edges": []})",
       "states[1].name: duplicate state name 'a'"},
      {"noinit", R"({"states": [{"name": "a", "player": "eve"}], "edges": []})",
       "initial: no initial state"},
      {"player", R"({"states": [{"name": "a", "player": "bob", "init": true}], "edges": []})",
       "states[0].player"},
      {"key", "{" + states + R"(, "edges": [], "edge": []})", "edge: unknown key"},
      {"syntax", "{" + states + R"(, "edges": [})", "malformed JSON"},
  };
  for (const auto& c : cases) {
    const std::string path = write_game(c.name, c.text);
    const Result r = run({"solve", path, "--objective", "admissible", "--budget", "3"});
    EXPECT_EQ(r.code, 1) << c.name;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
  }
  const Result o = run({"solve", kToys + "example-1.json", "--task", "F a"});
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("--task does not apply to a game file"), std::string::npos) << o.err;
}

}  // namespace
