// Hostile command lines (issue 12), table-driven: each input family gets a located error
// with the right exit code, or a correct result; plus every command of README.md's code
// blocks, run as written from the build, and a DOT strategy rendered by Graphviz.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/cli_run.hpp"
#include "tests/common/scratch.hpp"

namespace {

using quasar::test::read_file;
using quasar::test::ScratchDir;

using namespace quasar::test;
namespace fs = std::filesystem;

/// minmax-2 (value 9 with weight 1) with some keys replaced, as a scenario file in `dir`.
std::string scenario(const ScratchDir& dir, const std::string& patch_json) {
  auto j = nlohmann::json::parse(read_file(src("examples/tests/games/minmax-2.json")));
  j["domain"] = src("domains/franka-hri.pddl");
  j["problem"] = src("examples/tests/games/problem.pddl");
  const auto patch = nlohmann::json::parse(patch_json);
  for (auto it = patch.begin(); it != patch.end(); ++it) j[it.key()] = it.value();
  return dir.file("s.json", j.dump());
}

struct Case {
  const char* what;
  std::vector<std::string> args;  // "@S" = the patched scenario, "@D" = the scratch dir
  const char* patch;              // scenario keys to replace ("" = none)
  int code;
  const char* fragment;  // in stderr (or stdout if `in_stdout`)
  bool in_stdout = false;
};

TEST(HostileInputs, Table) {
  const std::string game = src("examples/tests/games/minmax-2.json");
  const std::string lost = src("examples/tests/games/minmax-1.json");
  const std::string problem = src("examples/tests/games/problem.pddl");
  const Case cases[] = {
      // checked arithmetic
      {"weight 2^62 overflows the value",
       {"solve", game, "--set", "weight=4611686018427387904"},
       "",
       1,
       "explicit engine: the value overflows 64-bit integers"},
      {"symbolic overflow is an input error",
       {"solve", game, "--set", "weight=4611686018427387904", "--engine", "symbolic"},
       "",
       1,
       "input error: symbolic engine: the value overflows"},
      {"weight 3e18 is exact",
       {"solve", game, "--set", "weight=3e18", "--json"},
       "",
       0,
       "\"value\":6000000000000000010",
       true},
      {"weight 3e18 symbolic",
       {"solve", game, "--set", "weight=3e18", "--json", "--engine", "symbolic"},
       "",
       0,
       "\"value\":6000000000000000010",
       true},
      {"weight above 2^53 (docs/modelling.md)",
       {"solve", game, "--weight", "4611686018427387905"},
       "",
       1,
       "--weight: the weighting factor must be at most 2^53"},
      {"fractional weight", {"solve", game, "--weight", "2.5"}, "", 1, "integer >= 1"},
      // scenario numbers and types
      {"human_bound too big",
       {"solve", "@S"},
       R"({"human_bound": 4294967296})",
       1,
       "\"human_bound\" must be an integer from 0 to 4294967295 (got 4294967296)"},
      {"human_bound fraction",
       {"solve", "@S"},
       R"({"human_bound": 2.7})",
       1,
       "\"human_bound\" must be an integer"},
      {"weight of the wrong type",
       {"solve", "@S"},
       R"({"weight": "3"})",
       1,
       "\"weight\" must be a number (got string)"},
      {"bool of the wrong type",
       {"solve", "@S"},
       R"({"unit_costs": "yes"})",
       1,
       "\"unit_costs\" must be true or false"},
      {"set value of the wrong type",
       {"solve", "@S"},
       R"({"set": {"weight": [1]}})",
       1,
       "\"set.weight\" must be a number"},
      {"--set weight beats the file",
       {"solve", "@S", "--set", "weight=7", "--json"},
       R"({"weight": 1})",
       0,
       "\"value\":24",
       true},  // 9 with the file's weight 1
      {"--weight beats the file",
       {"solve", "@S", "--weight", "7", "--json"},
       R"({"weight": 1})",
       0,
       "\"value\":24",
       true},
      // options that do not apply
      {"node limit on the explicit engine",
       {"solve", game, "--node-limit", "100"},
       "",
       1,
       "--node-limit bounds decision diagrams"},
      {"--tr on the explicit engine",
       {"solve", game, "--tr", "monolithic"},
       "",
       1,
       "--tr applies to the symbolic engine only"},
      {"unit costs and a weight",
       {"solve", game, "--unit-costs", "--weight", "2"},
       "",
       1,
       "--unit-costs makes every robot action cost 1"},
      {"weight twice",
       {"solve", game, "--weight", "2", "--set", "weight=3"},
       "",
       1,
       "both set the weight"},
      {"--all-optimal without --verify", {"solve", game, "--all-optimal"}, "", 1, "--verify"},
      {"--seed without a random rollout",
       {"solve", game, "--seed", "3"},
       "",
       0,
       "warning: --seed is ignored"},
      // exit codes
      {"never-true atom",
       {"solve", "--problem", src("examples/iros23/varying_locs/p00.pddl"), "--task",
        "F(\"on(b0,else)\")"},
       "",
       2,
       "the atom 'on(b0,else)' can never hold",
       true},
      // `game` reads the task as `solve` does: the constant atom is noted, not an error.
      {"never-true atom, game",
       {"game", "--problem", src("examples/iros23/varying_locs/p00.pddl"), "--task",
        "F(\"on(b0,else)\")"},
       "",
       0,
       "the atom 'on(b0,else)' can never hold"},
      {"task syntax error, game", {"game", game, "--task", "F(p01 &"}, "", 1, "<task>"},
      {"unknown atom stays an error",
       {"solve", game, "--task", "F(\"on(b9,l1)\")"},
       "",
       1,
       "unknown atomic proposition"},
      {"lost game is explained",
       {"solve", lost},
       "",
       2,
       "why: the human has a counter to every robot action",
       true},
      {"lost game, symbolic",
       {"solve", lost, "--engine", "symbolic"},
       "",
       2,
       "moves that matter: step",
       true},
      {"json error",
       {"solve", game, "--task", "F(p01 &", "--json"},
       "",
       1,
       "{\"error\":{\"column\":",
       true},
      {"json usage error",
       {"solve", game, "--objective", "best", "--json"},
       "",
       1,
       "\"kind\":\"usage\"",
       true},
      // files
      {"scenario is a directory", {"solve", "@D"}, "", 1, "is a directory"},
      {"problem is a directory",
       {"solve", "--problem", "@D", "--task", "F(a)"},
       "",
       1,
       "is a directory"},
      {"huge number in JSON", {"solve", "@S"}, R"({"weight": 1})", 0, ""},
      {"empty strategy path", {"solve", game, "--strategy-out", ""}, "", 1, "empty file name"},
      {"strategy to a device",
       {"solve", game, "--strategy-out", "/dev/null"},
       "",
       1,
       "'/dev/null' is a device"},
      {"strategy to a directory", {"solve", game, "--strategy-out", "@D"}, "", 1, "is a directory"},
      {"two JSON strategy files",
       {"solve", game, "--strategy-out", "@D/a.json", "--strategy-out", "@D/b.json"},
       "",
       1,
       "at most one JSON file and one DOT file"},
      // rollouts
      {"play longer than its step limit",
       {"solve", game, "--objective", "coop", "--rollout", "pass", "--max-steps", "2"},
       "",
       3,
       "did not finish the task within 2 steps"},
      // dfa
      {"empty trace accepted",
       {"dfa", "G(a)", "--empty-trace", "accept", "--json"},
       "",
       0,
       "\"states\":2",
       true},
      {"empty trace option checked",
       {"dfa", "G(a)", "--empty-trace", "sometimes"},
       "",
       1,
       "empty-trace"},
  };
  for (const auto& c : cases) {
    ScratchDir dir{"hard"};
    std::vector<std::string> args;
    const std::string s = scenario(dir, *c.patch ? c.patch : "{}");
    for (const auto& a : c.args) {
      std::string x = a;
      if (x == "@S") x = s;
      if (x.rfind("@D", 0) == 0) x = dir.path.string() + x.substr(2);
      args.push_back(x);
    }
    const Result r = run(args);
    EXPECT_EQ(r.code, c.code) << c.what << "\nstdout: " << r.out << "\nstderr: " << r.err;
    const std::string& text = c.in_stdout ? r.out : r.err;
    EXPECT_NE(text.find(c.fragment), std::string::npos)
        << c.what << ": expected '" << c.fragment << "' in " << (c.in_stdout ? "stdout" : "stderr")
        << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << c.what << ": " << r.err;
  }
}

TEST(HostileInputs, MalformedJsonNeverLeaksLibraryExceptions) {
  ScratchDir dir{"hard"};
  const std::pair<std::string, std::string> cases[] = {
      {"{\"name\": \"a\", \"weight\": 1e400}", "number overflow"},
      {"{\"name\": \"\xff\xfe\"}", "malformed JSON"},
      {"[1, 2", "malformed JSON"},
      {"{\"expect\": 3, \"problem\": \"p\", \"task\": \"F a\"}", "\"expect\" must be an object"}};
  for (const auto& [text, fragment] : cases) {
    const Result r = run({"solve", dir.file("bad.json", text), "--json"});
    EXPECT_EQ(r.code, 1) << text;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << text << ": " << r.err;
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    const auto j = json_of(r);  // the error as JSON on stdout, valid even for bad UTF-8
    EXPECT_EQ(j["error"]["kind"], "input") << r.out;
    EXPECT_EQ(j["error"]["file"], dir / "bad.json") << r.out;
  }
}

TEST(HostileInputs, JsonErrorCarriesTheLocation) {
  const Result r =
      run({"solve", src("examples/tests/games/minmax-2.json"), "--task", "F(p01 &", "--json"});
  const auto j = json_of(r);
  EXPECT_EQ(j["error"]["kind"], "input");
  EXPECT_EQ(j["error"]["line"], 1);
  EXPECT_TRUE(j["error"]["column"].is_number());
  EXPECT_TRUE(j["error"]["message"].is_string());
}

TEST(HostileInputs, PddlInitWeightOverflows) {
  ScratchDir dir{"hard"};
  std::string p = read_file(src("examples/tests/games/problem.pddl"));
  const auto at = p.find("(:init");
  ASSERT_NE(at, std::string::npos);
  p.insert(at + 6, " (= (weight) 4611686018427387904) ");
  const Result r = run(
      {"solve", "--problem", dir.file("p.pddl", p), "--alias-pij", "--task", "F(p01 & XF(p17))"});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("overflows 64-bit integers"), std::string::npos) << r.err;
}

TEST(HostileInputs, SymlinksAndFifosAreNotReplaced) {
  ScratchDir dir{"hard"};
  const std::string target = dir.file("target.json", "keep");
  const std::string link = dir / "link.json";
  fs::create_symlink(target, link);
  Result r = run({"solve", src("examples/tests/games/minmax-2.json"), "--strategy-out", link});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(target), "keep");
  const std::string fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  r = run({"solve", src("examples/tests/games/minmax-2.json"), "--strategy-out", fifo});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is a FIFO"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(Outputs, JsonAndDotTogetherAndTheDotLimitKeepsTheRun) {
  ScratchDir dir{"hard"};
  const std::string js = dir / "s.json", dot = dir / "s.dot";
  const std::string game = src("examples/tests/games/minmax-4.json");
  Result r = run({"solve", game, "--strategy-out", js, "--strategy-out", dot});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(js))["initial_value"], 4);
  EXPECT_EQ(read_file(dot).rfind("digraph strategy", 0), 0u);
  fs::remove(js);
  fs::remove(dot);
  r = run({"solve", game, "--strategy-out", js, "--strategy-out", dot, "--dot-max-states", "1",
           "--rollout", "adversarial"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("task completed, total cost 4"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(js));
  EXPECT_FALSE(fs::exists(dot));
}

TEST(Outputs, LostGameWritesTheHumanStrategyAndCounterPlay) {
  ScratchDir dir{"hard"};
  const std::string js = dir / "h.json";
  for (const char* engine : {"explicit", "symbolic"}) {
    const Result r = run({"solve", src("examples/tests/games/minmax-1.json"), "--engine", engine,
                          "--json", "--strategy-out", js});
    EXPECT_EQ(r.code, 2) << r.err;
    const auto j = json_of(r);
    ASSERT_TRUE(j.contains("counter_play")) << r.out;
    EXPECT_FALSE(j["counter_play"]["steps"].empty());
    const std::string end = j["counter_play"]["end"];
    EXPECT_TRUE(end == "cycle" || end == "stuck" || end == "max_steps") << end;
    const auto h = nlohmann::json::parse(read_file(js));
    EXPECT_EQ(h["player"], "human");
    ASSERT_FALSE(h["states"].empty());
    // Every robot action at a listed state has a counter leading to a listed state.
    for (const auto& st : h["states"])
      for (const auto& c : st["counters"])
        EXPECT_LT(c["to"].get<std::size_t>(), h["states"].size());
  }
}

// Graphviz renders DOT labels with real line breaks (no literal "\n").
TEST(Outputs, DotRendersInGraphviz) {
  if (std::system("dot -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz is not installed";
  ScratchDir dir{"hard"};
  const std::string dot = dir / "s.dot", svg = dir / "s.svg";
  const Result r = run({"solve", src("examples/tests/games/minmax-4.json"), "--strategy-out", dot});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(std::system(("dot -Tsvg " + quote(dot) + " -o " + quote(svg)).c_str()), 0);
  const std::string text = read_file(svg);
  EXPECT_NE(text.find(">dfa 0, value 4</text>"), std::string::npos) << text.substr(0, 2000);
  EXPECT_EQ(text.find("\\n"), std::string::npos);
}

// Every `build/quasar ...` command of README.md's code blocks, as written (continuation
// lines joined), from a scratch directory where build/, examples/ and domains/ point at the
// build and the checkout: files the commands write land there.
TEST(Readme, EveryCommandRunsAsWritten) {
  const std::string readme = read_file(src("README.md"));
  std::vector<std::string> commands;
  bool in_block = false;
  std::string pending;
  std::istringstream in(readme);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      continue;
    }
    if (!in_block) continue;
    if (!pending.empty()) {
      pending += " " + line;
    } else {
      const auto b = line.find_first_not_of(' ');
      if (b == std::string::npos || line.compare(b, 13, "build/quasar ") != 0) continue;
      pending = line.substr(b);
    }
    if (!pending.empty() && pending.back() == '\\') {
      pending.pop_back();
      continue;
    }
    if (!pending.empty()) {
      const auto hash = pending.find("   #");  // trailing comment
      commands.push_back(hash == std::string::npos ? pending : pending.substr(0, hash));
      pending.clear();
    }
  }
  ASSERT_GE(commands.size(), 5u);
  ScratchDir dir{"hard"};
  const fs::path bin = fs::path(QUASAR_BINARY).parent_path();
  fs::create_directory_symlink(bin, dir.path / "build");
  fs::create_directory_symlink(src("examples"), dir.path / "examples");
  fs::create_directory_symlink(src("domains"), dir.path / "domains");
  // What some commands must print (not only exit 0): the values the README's text gives.
  struct Expect {
    const char* command;  ///< a part of the README command
    const char* output;   ///< a part of its stdout
    bool seen = false;
  };
  std::vector<Expect> expects = {
      {"minmax-2.json --engine symbolic --tr monolithic --json", "\"value\":9,"},
      {"dfa   'F(p01 & XF(p17))' --hoa", "States: 3\n"},
      {"min-budget-f2.json --objective regret --engine symbolic", "regret:      7 "},
      {"--objective best-effort --budget 13 --json", "\"budget\":13,\"coop_value\":12,"},
      {"analyze examples/tests/games/minmax-2.json", "  1     9           5"},
      {"generate --boxes 3", "scenario.json"},
  };
  for (const auto& c : commands) {
    const std::string sh = "cd " + quote(dir.path.string()) + " && " + c + " > out.txt 2> err.txt";
    const int st = std::system(sh.c_str());
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    const std::string out = read_file(dir / "out.txt");
    EXPECT_EQ(code, 0) << c << "\nstdout: " << out << "\nstderr: " << read_file(dir / "err.txt");
    for (auto& e : expects)
      if (c.find(e.command) != std::string::npos) {
        e.seen = true;
        EXPECT_NE(out.find(e.output), std::string::npos) << c << "\nstdout: " << out;
      }
  }
  for (const auto& e : expects) EXPECT_TRUE(e.seen) << "no README command contains " << e.command;
}

/// CPU seconds (user + system) of every child reaped so far.
double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

struct TimedRun {
  Result r;
  double wall = 0, cpu = 0;
  std::string phase;  ///< from "time limit reached during PHASE"
};

TimedRun timed_solve(const std::string& scenario_file, const std::string& timeout,
                     const std::string& command = "solve") {
  TimedRun t;
  const double cpu0 = children_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  t.r = run({command, scenario_file, "--timeout", timeout});
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = children_cpu_seconds() - cpu0;
  std::smatch m;
  if (std::regex_search(t.r.err, m, std::regex("time limit reached during ([A-Za-z ()]+)")))
    t.phase = m[1].str();
  return t;
}

std::string generated_world(const ScratchDir& dir, const std::string& n) {
  const std::string out = dir / ("world" + n);
  const Result g = run({"generate", "--boxes", n, "--robot-locations", n, "--human-locations", n,
                        "--seed", "1", "--out", out});
  EXPECT_EQ(g.code, 0) << g.err;
  return out + "/scenario.json";
}

// --timeout is polled often enough everywhere, translation included (grounding, invariant
// synthesis, encoding) and per few states in exploration: on generated worlds whose
// translation or exploration alone takes seconds, the run ends within 10 % + 0.2 s of the
// limit, exits 1 and names the phase. CPU time is bounded too (waiting for a loaded machine
// does not inflate it).
TEST(Timeout, EndsWithinTheLimitAndNamesThePhase) {
  ScratchDir dir{"hard"};
  // 8 boxes, 8 + 8 locations: translation is fast, exploration is not.
  const TimedRun a = timed_solve(generated_world(dir, "8"), "1");
  EXPECT_EQ(a.r.code, 1) << a.r.out << a.r.err;
  EXPECT_FALSE(a.phase.empty()) << a.r.err;
  EXPECT_LE(a.wall, 1.3) << a.r.err;
  EXPECT_LE(a.cpu, 1.3) << a.r.err;
  // 32 boxes, 32 + 32 locations: grounding alone takes over 1.3 s of CPU.
  const TimedRun b = timed_solve(generated_world(dir, "32"), "1");
  EXPECT_EQ(b.r.code, 1) << b.r.out << b.r.err;
  EXPECT_NE(b.phase.find("PDDL"), std::string::npos) << "not stopped in translation: " << b.r.err;
  EXPECT_LE(b.wall, 1.3) << b.r.err;
  EXPECT_LE(b.cpu, 1.3) << b.r.err;
  // `quasar game` too (issue 20: it passed no deadline to the translator, and a 40 x 40 x
  // 40 world ran 12-22 s past a 3 s limit).
  const TimedRun c = timed_solve(generated_world(dir, "32"), "1", "game");
  EXPECT_EQ(c.r.code, 1) << c.r.out << c.r.err;
  EXPECT_NE(c.phase.find("PDDL"), std::string::npos) << "not stopped in translation: " << c.r.err;
  EXPECT_LE(c.wall, 1.3) << c.r.err;
  EXPECT_LE(c.cpu, 1.3) << c.r.err;
}

}  // namespace
