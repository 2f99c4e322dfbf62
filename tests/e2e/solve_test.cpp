// End-to-end tests of `quasar solve` (the built binary, QUASAR_BINARY) on the examples:
// exit codes 0/2/1, JSON keys, every example's stated reference value, no winning strategy,
// a DFA that accepts nothing, a timeout, a node limit, bad input messages, no half-written
// strategy files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/common/cli_run.hpp"

namespace {

using namespace quasar::test;
namespace fs = std::filesystem;

TEST(SolveCli, WinningScenarioJsonKeysAndExitCode) {
  const Result r = run({"solve", src("examples/tests/games/minmax-2.json"), "--json", "--verify"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  for (const char* k : {"objective", "engine", "tr", "value", "iterations", "bool_vars", "game",
                        "product", "time_s", "verified"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["objective"], "minmax");
  EXPECT_EQ(j["engine"], "explicit");
  EXPECT_EQ(j["value"], 9);
  EXPECT_EQ(j["iterations"], 17);
  EXPECT_EQ(j["game"]["states"], 107);
  EXPECT_EQ(j["game"]["edges"], 340);
  EXPECT_TRUE(j["product"].contains("states"));
  EXPECT_TRUE(j["product"].contains("edges"));
  EXPECT_TRUE(j["time_s"].contains("solve"));
  EXPECT_EQ(j["verified"], true);
}

TEST(SolveCli, EveryExampleMatchesItsReferenceValue) {
  // Small and medium examples (the big IROS'23 instances are benchmarks).
  const std::vector<std::string> skip = {
      "varying_boxes/p04", "varying_locs/p06",  "varying_locs/p07", "varying_locs/p08",
      "varying_locs/p09",  "varying_boxes/p03", "examples/kitchen"};
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(src("examples"))) {
    if (e.path().extension() != ".json") continue;
    const std::string path = e.path().string();
    bool skipped = false;
    for (const auto& s : skip) skipped |= path.find(s) != std::string::npos;
    if (skipped) continue;
    std::ifstream in(path);
    const auto sc = nlohmann::json::parse(in);
    if (!sc.contains("expect")) continue;
    SCOPED_TRACE(path);
    const Result r = run({"solve", path, "--json", "--verify"});
    const auto j = json_of(r);
    const auto& ex = sc["expect"];
    if (ex.contains("value")) {
      EXPECT_EQ(j["value"], ex["value"]);
      EXPECT_EQ(r.code, ex["value"].is_null() ? 2 : 0) << r.err;
    }
    if (ex.contains("iterations")) {
      EXPECT_EQ(j["iterations"], ex["iterations"]);
    }
    for (const char* k : {"min_budget", "budget"})  // regret scenarios
      if (ex.contains(k)) {
        EXPECT_EQ(j[k], ex[k]) << k;
      }
    EXPECT_EQ(j["verified"], true) << j.dump();
    ++checked;
  }
  EXPECT_GE(checked, 35);
}

TEST(SolveCli, NoWinningStrategyExitsTwo) {
  Result r = run({"solve", src("examples/tests/games/minmax-1.json")});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no winning strategy: the human can always prevent the task"),
            std::string::npos)
      << r.out;
  r = run({"solve", src("examples/tests/games/minmax-1.json"), "--json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(json_of(r)["value"].is_null());
}

TEST(SolveCli, UnsatisfiableTaskExitsTwo) {
  // A formula whose DFA accepts nothing.
  const Result r = run({"solve", src("examples/tests/games/minmax-2.json"), "--task",
                        "F(p01) & G(!p01)", "--json", "--verify"});
  EXPECT_EQ(r.code, 2) << r.err;
  const auto j = json_of(r);
  EXPECT_TRUE(j["value"].is_null());
  EXPECT_EQ(j["verified"], true);
}

TEST(SolveCli, FlagsOnlyAndOverrides) {
  const Result r =
      run({"solve", "--domain", src("domains/franka-hri.pddl"), "--problem",
           src("examples/tests/regret/problem_1.pddl"), "--task", "F(b0l1) | F(b1l7)", "--alias",
           "b0l1=on(b0,l1)", "--alias", "b1l7=on(b1,l7)", "--weight", "3", "--json", "--verify"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_of(r)["value"], 4);
  // Flags override the file: the same scenario as cooperative.
  const Result c =
      run({"solve", src("examples/tests/games/minmax-2.json"), "--objective", "coop", "--json"});
  EXPECT_EQ(c.code, 0);
  EXPECT_EQ(json_of(c)["value"], 5);
  EXPECT_EQ(json_of(c)["iterations"], 13);
}

TEST(SolveCli, RolloutAndStrategyFiles) {
  const fs::path dir = fs::temp_directory_path() / ("quasar-e2e-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string js = (dir / "s.json").string(), dot = (dir / "s.dot").string();
  Result r = run({"solve", src("examples/tests/games/minmax-4.json"), "--rollout", "adversarial",
                  "--strategy-out", js});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rollout (adversarial human):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 1: "), std::string::npos);
  EXPECT_NE(r.out.find("task completed, total cost 4"), std::string::npos) << r.out;
  std::ifstream in(js);
  const auto sj = nlohmann::json::parse(in);
  EXPECT_EQ(sj["initial_value"], 4);
  r = run({"solve", src("examples/tests/games/minmax-4.json"), "--strategy-out", dot, "--rollout",
           "random", "--seed", "5"});
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream d(dot);
  std::stringstream ss;
  ss << d.rdbuf();
  EXPECT_EQ(ss.str().rfind("digraph strategy", 0), 0u);
  fs::remove_all(dir);
}

TEST(SolveCli, TimeoutLeavesNoStrategyFile) {
  const fs::path dir = fs::temp_directory_path() / ("quasar-e2e-t-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "s.json").string();
  const Result r = run({"solve", src("examples/iros23/varying_boxes/p03.json"), "--timeout", "0.05",
                        "--strategy-out", out});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("time limit"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));  // neither the file nor a temporary
  fs::remove_all(dir);
}

TEST(SolveCli, NodeLimitHitSymbolic) {
  const Result r = run({"solve", src("examples/iros23/varying_boxes/p01.json"), "--engine",
                        "symbolic", "--node-limit", "2000"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("node limit"), std::string::npos) << r.err;
}

TEST(SolveCli, SymbolicEngineAgrees) {
  for (const char* tr : {"monolithic", "partitioned"}) {
    const Result r = run({"solve", src("examples/tests/games/minmax-arch1.json"), "--engine",
                          "symbolic", "--tr", tr, "--json", "--verify"});
    EXPECT_EQ(r.code, 0) << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["value"], 12);
    EXPECT_EQ(j["iterations"], 17);
    EXPECT_EQ(j["tr"], tr);
    EXPECT_EQ(j["verified"], true);
  }
}

TEST(SolveCli, BadInputMessages) {
  Result r = run({"solve", "/nonexistent/scenario.json"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cannot read scenario file"), std::string::npos) << r.err;
  r = run({"solve", src("examples/tests/games/minmax-2.json"), "--objective", "maximal"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown objective"), std::string::npos) << r.err;
  r = run({"solve", src("examples/tests/games/minmax-2.json"), "--task", "F(p99 & nosuchatom)"});
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(r.err.empty());
  r = run({"solve", src("examples/tests/games/minmax-2.json"), "--task", "F(p01 &"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("input error"), std::string::npos) << r.err;
  r = run({"solve", src("examples/tests/games/minmax-2.json"), "--rollout", "sometimes"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown human policy"), std::string::npos) << r.err;
  r = run({"solve"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("need a scenario file"), std::string::npos) << r.err;
}

}  // namespace

namespace {

// One set of world options: solve and game take the same flags with the same defaults
// (franka-hri when no domain is given), and a scenario file's settings are overridden by flags.
TEST(WorldOptions, SolveAndGameShareDefaultsAndOverrides) {
  auto r = run({"solve", "--problem", src("examples/iros23/varying_locs/p00.pddl"), "--alias-pij",
                "--task", "F(p01 & p22)", "--weight", "3", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"value\":24"), std::string::npos) << r.out;
  r = run({"game", "--problem", src("examples/iros23/varying_locs/p00.pddl"), "--human-action",
           "human-move", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("franka-hri.pddl"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"states\": 2287"), std::string::npos) << r.out;
  // game reads a scenario file too; --task given on the command line wins over the file's.
  r = run({"game", src("examples/tests/games/minmax-2.json"), "--task", "F(p01)", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"dfa_states\": 2"), std::string::npos) << r.out;
  r = run({"game", src("examples/tests/games/minmax-2.json"), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"dfa_states\": 3"), std::string::npos) << r.out;
  r = run({"game"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("need a scenario file or --problem"), std::string::npos) << r.err;
  r = run({"solve", "--problem", src("examples/iros23/varying_locs/p00.pddl")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("need a task"), std::string::npos) << r.err;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("quasar-e2e-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

TEST(GenerateCli, SameSeedSameBytesAndTheWorldSolves) {
  const fs::path a = fresh_dir("gen-a"), b = fresh_dir("gen-b"), c = fresh_dir("gen-c");
  const std::vector<std::string> base = {"generate", "--boxes",           "2", "--robot-locations",
                                         "3",        "--human-locations", "2", "--seed",
                                         "11"};
  auto with_out = [&](std::vector<std::string> args, const fs::path& d) {
    args.push_back("--out");
    args.push_back(d.string());
    return run(args);
  };
  ASSERT_EQ(with_out(base, a).code, 0);
  ASSERT_EQ(with_out(base, b).code, 0);
  for (const char* f : {"problem.pddl", "scenario.json"}) {
    EXPECT_FALSE(read_all(a / f).empty()) << f;
    EXPECT_EQ(read_all(a / f), read_all(b / f)) << f;
  }
  std::vector<std::string> other = base;
  other[8] = "12";
  ASSERT_EQ(with_out(other, c).code, 0);
  EXPECT_NE(read_all(a / "problem.pddl") + read_all(a / "scenario.json"),
            read_all(c / "problem.pddl") + read_all(c / "scenario.json"));
  // Half the boxes (rounded up) start in the human region (l3, l4 here).
  const std::string prob = read_all(a / "problem.pddl");
  EXPECT_TRUE(prob.find(" l3)") != std::string::npos || prob.find(" l4)") != std::string::npos)
      << prob;
  // The scenario is an ordinary one: solve (both explicit stores) and game read it.
  const Result r = run({"solve", (a / "scenario.json").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_TRUE(j["value"].is_number());
  EXPECT_GT(j["memory_mb"].get<double>(), 0.0);
  const Result g =
      run({"solve", (a / "scenario.json").string(), "--json", "--explicit-store", "graph"});
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(json_of(g)["value"], j["value"]);
  EXPECT_EQ(json_of(g)["iterations"], j["iterations"]);
  const Result s = run({"solve", (a / "scenario.json").string(), "--json", "--engine", "symbolic"});
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(json_of(s)["value"], j["value"]);
  const Result gm = run({"game", (a / "scenario.json").string(), "--json"});
  ASSERT_EQ(gm.code, 0) << gm.err;
  EXPECT_EQ(json_of(gm)["states"], j["game"]["states"]);
  EXPECT_GT(json_of(gm)["memory_mb"].get<double>(), 0.0);
  // The word kind: two layouts, one of which must be reached.
  std::vector<std::string> word = base;
  word.insert(word.end(), {"--task-kind", "word"});
  ASSERT_EQ(with_out(word, c).code, 0);
  EXPECT_NE(read_all(c / "scenario.json").find(" | "), std::string::npos);
  EXPECT_EQ(run({"solve", (c / "scenario.json").string()}).code, 0);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// --task-boxes K: the same placement and goals as the full world, the task (and :goal)
// on b0..b{K-1} only; K = N is the default output byte for byte.
TEST(GenerateCli, TaskBoxesNamesOnlyTheFirstKBoxes) {
  const fs::path all = fresh_dir("gen-tb-all"), k3 = fresh_dir("gen-tb-3"),
                 k1 = fresh_dir("gen-tb-1");
  const std::vector<std::string> base = {"generate", "--boxes",           "3", "--robot-locations",
                                         "4",        "--human-locations", "2", "--seed",
                                         "5"};
  auto gen = [&](std::vector<std::string> args, const fs::path& d) {
    args.insert(args.end(), {"--out", d.string()});
    return run(args);
  };
  ASSERT_EQ(gen(base, all).code, 0);
  std::vector<std::string> a3 = base, a1 = base;
  a3.insert(a3.end(), {"--task-boxes", "3"});
  a1.insert(a1.end(), {"--task-boxes", "1"});
  ASSERT_EQ(gen(a3, k3).code, 0);
  ASSERT_EQ(gen(a1, k1).code, 0);
  for (const char* f : {"problem.pddl", "scenario.json"})
    EXPECT_EQ(read_all(all / f), read_all(k3 / f)) << f;
  const std::string full = read_all(all / "problem.pddl"), one = read_all(k1 / "problem.pddl");
  // Same objects and starts (the :init block), the goal on b0 only.
  auto between = [](const std::string& s, const std::string& a, const std::string& b) {
    const auto i = s.find(a);
    return s.substr(i, s.find(b, i) - i);
  };
  EXPECT_EQ(between(full, "(:objects", "(:goal"), between(one, "(:objects", "(:goal"));
  const std::string goal = between(one, "(:goal", "\n");
  EXPECT_NE(goal.find("(on b0 "), std::string::npos) << goal;
  EXPECT_EQ(goal.find("(on b1 "), std::string::npos) << goal;
  EXPECT_NE(between(full, "(:goal", "\n").find(goal.substr(0, goal.size() - 2)), std::string::npos)
      << goal;
  const auto sc = nlohmann::json::parse(read_all(k1 / "scenario.json"));
  EXPECT_EQ(sc["task"], "F(g0)");
  EXPECT_EQ(sc["aliases"].size(), 1u);
  EXPECT_NE(one.find("--task-boxes 1"), std::string::npos);
  // Fewer goals: never more expensive than the full task.
  const Result rf = run({"solve", (all / "scenario.json").string(), "--json"});
  const Result r1 = run({"solve", (k1 / "scenario.json").string(), "--json"});
  ASSERT_EQ(rf.code, 0) << rf.err;
  ASSERT_EQ(r1.code, 0) << r1.err;
  EXPECT_LE(json_of(r1)["value"].get<double>(), json_of(rf)["value"].get<double>());
  for (const auto& d : {all, k3, k1}) fs::remove_all(d);
}

// --symmetry on: the same value, the quotient's sizes, the "symmetry" object; a bad mode
// names the option.
TEST(SolveCli, SymmetryOnReportsTheReductionAndKeepsTheValue) {
  const std::string w = src("examples/iros23/varying_boxes/p01.json");
  const Result off = run({"solve", w, "--json"});
  const Result on = run({"solve", w, "--json", "--symmetry", "on", "--verify"});
  ASSERT_EQ(off.code, 0) << off.err;
  ASSERT_EQ(on.code, 0) << on.err;
  const auto a = json_of(off), b = json_of(on);
  EXPECT_EQ(a["value"], b["value"]);
  EXPECT_EQ(a["iterations"], b["iterations"]);
  EXPECT_EQ(b["verified"], true);
  EXPECT_FALSE(a.contains("symmetry"));
  ASSERT_TRUE(b.contains("symmetry"));
  EXPECT_EQ(b["symmetry"]["reduced"], true);
  EXPECT_EQ(b["symmetry"]["states_before"], a["game"]["states"]);
  EXPECT_EQ(b["symmetry"]["states_after"], b["game"]["states"]);
  EXPECT_LT(b["game"]["states"].get<std::uint64_t>(), a["game"]["states"].get<std::uint64_t>());
  const Result text = run({"solve", w, "--symmetry", "auto"});
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("symmetry:"), std::string::npos) << text.out;
  const Result bad = run({"solve", w, "--symmetry", "maybe"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--symmetry"), std::string::npos) << bad.err;
}

TEST(GenerateCli, BadOptionsNameTheOption) {
  const fs::path d = fresh_dir("gen-bad");
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Case> cases = {
      {{"--boxes", "0", "--robot-locations", "2", "--human-locations", "2"}, "--boxes"},
      {{"--boxes", "4", "--robot-locations", "2", "--human-locations", "2"}, "must exceed"},
      {{"--boxes", "1", "--robot-locations", "2", "--human-locations", "2", "--task-kind", "poem"},
       "--task-kind"},
      {{"--boxes", "1", "--robot-locations", "2", "--human-locations", "2", "--objective", "max"},
       "objective"},
      {{"--boxes", "1", "--robot-locations", "x", "--human-locations", "2"}, "--robot-locations"},
      {{"--boxes", "1", "--human-locations", "2"}, "--robot-locations"},
      {{"--boxes", "2", "--robot-locations", "2", "--human-locations", "2", "--task-boxes", "3"},
       "--task-boxes"},
      {{"--boxes", "2", "--robot-locations", "2", "--human-locations", "2", "--task-boxes", "0"},
       "--task-boxes"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"generate", "--seed", "1", "--out", d.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Result r = run(args);
    EXPECT_EQ(r.code, 1) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "problem.pddl")) << c.says;
  }
  // An output path that is a file, not a directory.
  const fs::path f = fresh_dir("gen-file");
  std::ofstream(f.string()) << "x";
  const Result r = run({"generate", "--boxes", "1", "--robot-locations", "2", "--human-locations",
                        "1", "--seed", "1", "--out", f.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(f.string()), std::string::npos) << r.err;
  fs::remove(f);
}

TEST(SolveCli, MemoryLimitIsACleanErrorWithNoOutput) {
  // varying_boxes/p03 needs 41 MB (compact) to 120 MB (symbolic) resident; 40 MiB of address space
  // cannot hold it. The sanitizer runtime must return null instead of aborting for bad_alloc to
  // reach quasar.
  ::setenv("ASAN_OPTIONS", "allocator_may_return_null=1", 1);
  const fs::path out = fresh_dir("memlimit.json");
  for (const char* store : {"graph", "compact"}) {
    const Result r =
        run({"solve", src("examples/iros23/varying_boxes/p03.json"), "--explicit-store", store,
             "--memory-limit", "40", "--strategy-out", out.string(), "--json"});
    EXPECT_EQ(r.code, 1) << store << ": " << r.err;
    EXPECT_NE(r.err.find("memory limit reached"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty() || r.out.find("\"error\"") != std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << store;
  }
  // The symbolic engine's kernel turns the failed allocation into the same error.
  const Result s = run({"solve", src("examples/iros23/varying_boxes/p03.json"), "--engine",
                        "symbolic", "--memory-limit", "40"});
  EXPECT_EQ(s.code, 1) << s.err;
  EXPECT_NE(s.err.find("memory limit reached"), std::string::npos) << s.err;
  // A limit that suffices changes nothing.
  const Result ok =
      run({"solve", src("examples/tests/games/minmax-2.json"), "--memory-limit", "2000", "--json"});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(json_of(ok)["value"], 9);
  ::unsetenv("ASAN_OPTIONS");
}

}  // namespace

namespace {

// --- regret (REFERENCE-SEMANTICS.md §6, vectors §8.2 / §8.3) -----------------------------

void expect_counts(const nlohmann::json& g, const char* leaf_key, std::uint64_t states,
                   std::uint64_t leaves, std::uint64_t edges) {
  EXPECT_EQ(g["states"], states) << g.dump();
  EXPECT_EQ(g["leaves"], leaves) << g.dump();
  EXPECT_EQ(g["edges"], edges) << g.dump();
  EXPECT_TRUE(g[leaf_key].is_array()) << g.dump();
}

TEST(SolveRegret, JsonKeysAndVectorF2) {
  for (const char* alg : {"vi", "fast"}) {
    SCOPED_TRACE(alg);
    const Result r = run({"solve", src("examples/tests/regret/regret-f2.json"), "--json",
                          "--verify", "--algorithm", alg, "--count-graphs"});
    EXPECT_EQ(r.code, 0) << r.err;
    const auto j = json_of(r);
    for (const char* k :
         {"objective", "value", "min_budget", "budget", "coop_value", "graph_of_utility",
          "graph_of_best_response", "iterations", "engine", "tr", "time_s", "verified"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["objective"], "regret");
    EXPECT_EQ(j["value"], 7);
    EXPECT_EQ(j["min_budget"], 8);
    EXPECT_EQ(j["budget"], 10);
    EXPECT_EQ(j["coop_value"], 1);
    EXPECT_EQ(j["engine"], "explicit");
    EXPECT_TRUE(j["tr"].is_null());
    EXPECT_EQ(j["verified"], true);
    expect_counts(j["graph_of_utility"], "leaf_utilities", 284, 105, 1445);
    expect_counts(j["graph_of_best_response"], "leaf_regrets", 438, 168, 2223);
    EXPECT_EQ(j["graph_of_utility"]["leaf_utilities"],
              nlohmann::json({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(j["graph_of_best_response"]["leaf_regrets"],
              nlohmann::json({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    for (const char* k : {"minmax", "coop", "regret"}) EXPECT_TRUE(j["iterations"].contains(k));
    if (std::string(alg) == "vi") {
      EXPECT_EQ(j["iterations"]["coop"], 4);
      EXPECT_EQ(j["iterations"]["regret"], 5);
    } else {
      EXPECT_TRUE(j["iterations"]["coop"].is_null());
    }
  }
  // The fast algorithm without --count-graphs says it did not count.
  const auto j = json_of(
      run({"solve", src("examples/tests/regret/regret-f2.json"), "--json", "--algorithm", "fast"}));
  EXPECT_EQ(j["value"], 7);
  EXPECT_TRUE(j["graph_of_utility"]["states"].is_null());
  EXPECT_TRUE(j["graph_of_best_response"]["edges"].is_null());
}

// The symbolic engine through the CLI: same JSON as the oracle, the checker accepts its
// strategy; --utility-zero-code gives the reference's symbolic coop count (§9.4).
TEST(SolveRegret, SymbolicEngine) {
  for (const char* tr : {"monolithic", "partitioned"}) {
    SCOPED_TRACE(tr);
    const Result r = run({"solve", src("examples/tests/regret/regret-f3.json"), "--json",
                          "--verify", "--engine", "symbolic", "--tr", tr});
    EXPECT_EQ(r.code, 0) << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["value"], 11);
    EXPECT_EQ(j["engine"], "symbolic");
    EXPECT_EQ(j["tr"], tr);
    EXPECT_EQ(j["verified"], true);
    expect_counts(j["graph_of_utility"], "leaf_utilities", 483, 167, 2623);
    expect_counts(j["graph_of_best_response"], "leaf_regrets", 1028, 368, 5625);
    EXPECT_EQ(j["iterations"]["coop"], 4);
    EXPECT_EQ(j["iterations"]["regret"], 5);
  }
  const auto j = json_of(run({"solve", src("examples/tests/regret/regret-f3.json"), "--json",
                              "--engine", "symbolic", "--utility-zero-code"}));
  EXPECT_EQ(j["iterations"]["coop"], 5);
  EXPECT_EQ(j["value"], 11);
}

TEST(SolveRegret, BudgetOptions) {
  const std::string f2 = src("examples/tests/regret/regret-f2.json");
  // --budget B (scenario 1 of the paper) and --reg-factor F, computed exactly.
  auto j = json_of(run({"solve", f2, "--json", "--budget", "10"}));
  EXPECT_EQ(j["budget"], 10);
  EXPECT_EQ(j["value"], 7);
  j = json_of(run({"solve", f2, "--json", "--reg-factor", "1.1", "--algorithm", "fast"}));
  EXPECT_EQ(j["budget"], 9);  // ceil(1.1 x 8) = ceil(8.8); exact, not float
  j = json_of(run({"solve", f2, "--json", "--reg-factor", "2", "--algorithm", "fast"}));
  EXPECT_EQ(j["budget"], 16);
  j = json_of(run({"solve", f2, "--json", "--budget", "8", "--algorithm", "fast", "--verify"}));
  EXPECT_EQ(j["budget"], 8);
  EXPECT_EQ(j["verified"], true);
  // Bad budgets: clear errors naming the option, exit 1, nothing on stdout.
  struct Bad {
    std::vector<std::string> args;
    std::string needle;
  };
  const std::vector<Bad> bad = {
      {{"--budget", "7"}, "--budget 7 is below the min budget 8"},
      {{"--budget", "-1"}, "--budget: an integer from 0..2147483647 is needed, got '-1'"},
      {{"--reg-factor", "0.9"}, "--reg-factor '0.9': must be >= 1"},
      {{"--reg-factor", "-2"}, "--reg-factor '-2'"},
      {{"--reg-factor", "1e3"}, "--reg-factor '1e3'"},
      {{"--budget", "10", "--reg-factor", "1.5"}, "--budget or --reg-factor, not both"},
  };
  for (const Bad& b : bad) {
    std::vector<std::string> args = {"solve", f2};
    args.insert(args.end(), b.args.begin(), b.args.end());
    const Result r = run(args);
    EXPECT_EQ(r.code, 1) << b.needle;
    EXPECT_NE(r.err.find(b.needle), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // `play` reads the two flags through the same function.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"play", f2, "--budget", "10", "--reg-factor", "1.5"},
        std::vector<std::string>{"play", f2, "--reg-factor", ""}}) {
    const Result p = run(args);
    EXPECT_EQ(p.code, 1);
    EXPECT_NE(p.err.find(args.back() == "" ? "--reg-factor: empty value"
                                           : "give --budget or --reg-factor, not both"),
              std::string::npos)
        << p.err;
  }
  // --budget on a non-regret objective is an error.
  const Result r = run({"solve", f2, "--objective", "minmax", "--budget", "9"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("need --objective regret"), std::string::npos) << r.err;
}

TEST(SolveRegret, NoWinningMinMaxExitsTwo) {
  const Result r =
      run({"solve", src("examples/tests/games/minmax-1.json"), "--objective", "regret", "--json"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(json_of(r)["value"].is_null());
  EXPECT_NE(r.err.find("no winning min-max strategy"), std::string::npos) << r.err;
}

TEST(SolveRegret, StrategyFilesAndRollout) {
  const fs::path dir = fs::temp_directory_path() / ("quasar-regret-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string js = (dir / "s.json").string(), dot = (dir / "s.dot").string();
  const std::string f3 = src("examples/tests/regret/regret-f3.json");
  Result r = run({"solve", f3, "--strategy-out", js, "--rollout", "adversarial"});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* needle : {"utility 0, best alternative inf, regret value 11",
                             "human:", "regret 11", "robot: transit(b0"})
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << "\n" << r.out;
  std::ifstream in(js);
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["objective"], "regret");
  EXPECT_EQ(s["budget"], 15);
  EXPECT_EQ(s["regret"], 11);
  ASSERT_FALSE(s["states"].empty());
  const auto& s0 = s["states"][0];
  EXPECT_EQ(s0["u"], 0);
  EXPECT_TRUE(s0["b"].is_null());
  EXPECT_EQ(s0["regret"], 11);
  EXPECT_EQ(s0["optimal"].size(), 2u);  // {transit b0, transit b1} (§8.2)
  bool leaf = false;
  for (const auto& st : s["states"]) leaf |= st["accepting"].get<bool>();
  EXPECT_TRUE(leaf);
  r = run({"solve", f3, "--strategy-out", dot, "--algorithm", "fast", "--rollout", "random",
           "--seed", "3", "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["rollout"]["reached"], true);
  EXPECT_LE(j["rollout"]["regret"].get<int>(), 11);
  std::ifstream d(dot);
  std::stringstream ds;
  ds << d.rdbuf();
  EXPECT_NE(ds.str().find("digraph regret_strategy"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SolveRegret, MinMaxOneFlagAwayOnTheDemo) {
  const auto j = json_of(
      run({"solve", src("examples/aria-lab/scenario.json"), "--objective", "minmax", "--json"}));
  EXPECT_EQ(j["objective"], "minmax");
  EXPECT_EQ(j["value"], 28);
  // The scenario's fast (regret's fastest) becomes min-max's fastest, and the run says so.
  EXPECT_EQ(j["algorithm"], "dijkstra");
  EXPECT_TRUE(j["iterations"].is_null());
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_EQ(j["warnings"].back(),
            "the scenario's algorithm fast has no solver for --objective minmax on the explicit "
            "engine: using dijkstra (see quasar solve --list-engines)");
}

// §8.3 instances: regret 0 and the reference's G^u / G^br counts (release build only: the
// e2e tests do not run under the sanitizers).
TEST(SolveRegret, IrosInstancesCounts) {
  struct Row {
    std::string file;
    std::uint64_t gu_states, gu_leaves, gbr_edges;
    int min_budget, budget;
  };
  const std::vector<Row> rows = {
      {"examples/iros23/simple_problem.json", 328, 8, 989, 12, 15},
      {"examples/iros23/varying_boxes/p00.json", 1570, 16, 15055, 12, 15},
      {"examples/iros23/varying_locs/p00.json", 18809, 30, 141277, 24, 30},
      {"examples/iros23/varying_boxes/p01.json", 35215, 40, 438534, 24, 30},
  };
  for (const Row& row : rows) {
    for (const char* alg : {"vi", "fast"}) {
      SCOPED_TRACE(row.file + " " + alg);
      const auto j = json_of(run({"solve", src(row.file), "--objective", "regret", "--algorithm",
                                  alg, "--count-graphs", "--json", "--verify"}));
      EXPECT_EQ(j["value"], 0);
      EXPECT_EQ(j["min_budget"], row.min_budget);
      EXPECT_EQ(j["budget"], row.budget);
      EXPECT_EQ(j["graph_of_utility"]["states"], row.gu_states);
      EXPECT_EQ(j["graph_of_utility"]["leaves"], row.gu_leaves);
      EXPECT_EQ(j["graph_of_best_response"]["states"], row.gu_states);
      EXPECT_EQ(j["graph_of_best_response"]["leaves"], row.gu_leaves);
      EXPECT_EQ(j["graph_of_best_response"]["edges"], row.gbr_edges);
      EXPECT_EQ(j["verified"], true);
    }
  }
  // varying_boxes/p02: G^u 145363 / 120 (the reference's run stopped before G^br).
  const auto j = json_of(run({"solve", src("examples/iros23/varying_boxes/p02.json"), "--objective",
                              "regret", "--algorithm", "fast", "--count-graphs", "--json"}));
  EXPECT_EQ(j["value"], 0);
  EXPECT_EQ(j["graph_of_utility"]["states"], 145363);
  EXPECT_EQ(j["graph_of_utility"]["leaves"], 120);
  EXPECT_EQ(j["graph_of_utility"]["leaf_utilities"], nlohmann::json({24, 25, 26, 27, 28, 29, 30}));
}

}  // namespace

namespace {

// `--engine auto`, the default: one stderr line and "engine_choice" say what ran and why;
// a named engine makes no choice (no line, null).
TEST(SolveCli, AutoEngineSaysWhatItPicked) {
  const quasar::test::Result r = quasar::test::run(
      {"solve", quasar::test::src("examples/tests/games/minmax-2.json"), "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto j = quasar::test::json_of(r);
  EXPECT_EQ(j["engine"], "explicit");
  EXPECT_EQ(j["engine_choice"]["solver"], "explicit-compact");
  EXPECT_EQ(j["engine_choice"]["engine"], "explicit");
  EXPECT_EQ(j["engine_choice"]["algorithm"], "vi");
  EXPECT_NE(r.err.find("quasar: engine auto: explicit-compact (estimated explicit work"),
            std::string::npos)
      << r.err;
  const quasar::test::Result named =
      quasar::test::run({"solve", quasar::test::src("examples/tests/games/minmax-2.json"), "--json",
                         "--engine", "explicit"});
  EXPECT_TRUE(quasar::test::json_of(named)["engine_choice"].is_null());
  EXPECT_EQ(named.err.find("engine auto"), std::string::npos) << named.err;
  // A request only one engine has: auto takes it and says so.
  const quasar::test::Result layered =
      quasar::test::run({"solve", quasar::test::src("examples/tests/games/minmax-2.json"),
                         "--algorithm", "cost-layered"});
  EXPECT_EQ(layered.code, 0) << layered.err;
  EXPECT_NE(layered.out.find("engine symbolic"), std::string::npos) << layered.out;
  EXPECT_NE(layered.err.find("symbolic-cost-layered (only the symbolic engine has a solver"),
            std::string::npos)
      << layered.err;
  const quasar::test::Result warp = quasar::test::run(
      {"solve", quasar::test::src("examples/tests/games/minmax-2.json"), "--engine", "warp"});
  EXPECT_EQ(warp.code, 1);
}

}  // namespace
