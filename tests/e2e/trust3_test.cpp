// Issue 20 (trust III), the families of the third pass: what the alternating model charges,
// the messages that say what is wrong, the exit-code matrix.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/common/cli_run.hpp"
#include "tests/common/scratch.hpp"

namespace {

using namespace quasar::test;
namespace fs = std::filesystem;

// docs/semantics.md §3: when the human intervenes in the alternating model, the robot's
// chosen action is not applied but its cost is charged. A lamp the robot lights with
// `press` (cost 4); the human may `poke` once instead: min-max 8 (4 wasted), coop 4.
TEST(TrustSemantics, AlternatingChargesTheRobotsChoiceWhenTheHumanMovesFirst) {
  const ScratchDir dir("alt");
  const std::string d = dir.file("d.pddl",
                                 "(define (domain lamp) (:requirements :strips "
                                 ":negative-preconditions :action-costs)\n"
                                 " (:predicates (lit) (poked)) (:functions (total-cost) - number)\n"
                                 " (:action press :parameters () :precondition (not (lit))\n"
                                 "   :effect (and (lit) (increase (total-cost) 4)))\n"
                                 " (:action human-poke :parameters () :precondition (not (poked))\n"
                                 "   :effect (poked)))\n");
  const std::string p = dir.file("p.pddl", "(define (problem p) (:domain lamp) (:init))\n");
  const std::vector<std::string> base = {
      "solve",       "--domain",      d,   "--problem", p, "--task", "F(lit)", "--turns",
      "alternating", "--human-bound", "1", "--json"};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = base;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  EXPECT_EQ(json_of(run(with({}))).value("value", -1), 8);
  EXPECT_EQ(json_of(run(with({"--engine", "symbolic"}))).value("value", -1), 8);
  EXPECT_EQ(json_of(run(with({"--objective", "coop"}))).value("value", -1), 4);
  // The adversarial rollout: step 1 charges press (4) and leads to [poked], not [lit].
  std::vector<std::string> roll(base.begin(), base.end() - 1);
  roll.insert(roll.end(), {"--rollout", "adversarial"});
  const Result r = run(roll);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(
      r.out.find("step 1: [] k=1 dfa 0 | robot: press() | human: human-poke() | cost so far 4"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("step 2: [poked] k=0 dfa 0 | robot: press() | human: pass | cost so far 8"),
            std::string::npos)
      << r.out;
}

// The cost-layered attractor computes only the values at which a layer can change: with
// --weight 10000000 it used to compute 10^8 layers (minutes); now a few dozen, and its
// value is the explicit Dijkstra's.
TEST(TrustUnbounded, CostLayeredWithAHugeWeightComputesOnlyDistinctValues) {
  const std::string sc = src("examples/tests/games/minmax-2.json");
  const auto layered = json_of(run({"solve", sc, "--engine", "symbolic", "--algorithm",
                                    "cost-layered", "--weight", "10000000", "--json"}));
  const auto dijkstra =
      json_of(run({"solve", sc, "--algorithm", "dijkstra", "--weight", "10000000", "--json"}));
  ASSERT_TRUE(dijkstra["value"].is_number_integer()) << dijkstra;
  EXPECT_EQ(dijkstra["value"], 20000010);
  EXPECT_EQ(layered["value"], dijkstra["value"]);
  ASSERT_TRUE(layered["stats"].contains("layers_computed")) << layered["stats"];
  EXPECT_LT(layered["stats"]["layers_computed"].get<std::int64_t>(), 200);
  // Its layer count is still the last value plus c_max (as when every layer was computed).
  EXPECT_GE(layered["iterations"].get<std::int64_t>(), 20000010 + 10000000);
}

// Regret with a budget far above the game's costs: the unrolling engines (vi, symbolic) do
// work that grows with B (G^u has a layer per unit of budget, G^br a state per b value):
// --budget 100000 on an 85-state game ran > 40 s. They refuse such a B before they unroll,
// naming how B was chosen; `fast` (no unrolling) solves it at once with the same regret.
TEST(TrustUnbounded, RegretBudgetBeyondTheUnrollingLimitIsRefusedFirst) {
  const std::string sc = src("examples/tests/regret/regret-f2.json");
  // The explicit engine's regret default is fast (no unrolling): name the reference pipeline.
  const Result vi = run({"solve", sc, "--budget", "100000", "--algorithm", "vi"});
  EXPECT_EQ(vi.code, 1);
  EXPECT_NE(vi.err.find("--budget 100000: the reference pipeline (--algorithm vi) unrolls the "
                        "game by utility, one layer per unit of budget (100001 layers), and takes "
                        "at most B = 4096; use --algorithm fast"),
            std::string::npos)
      << vi.err;
  const Result sym = run({"solve", sc, "--budget", "100000", "--engine", "symbolic"});
  EXPECT_EQ(sym.code, 1);
  EXPECT_NE(sym.err.find("the symbolic regret engine unrolls"), std::string::npos) << sym.err;
  const Result factor = run({"solve", sc, "--reg-factor", "5000", "--algorithm", "vi"});
  EXPECT_EQ(factor.code, 1);
  EXPECT_NE(factor.err.find("B = ceil(--reg-factor x min budget) = "), std::string::npos)
      << factor.err;
  const auto fast = json_of(run({"solve", sc, "--budget", "100000", "--json"}));  // fast
  EXPECT_EQ(fast["value"], 7);
  EXPECT_EQ(fast["budget"], 100000);
  // Just above the limit: refused; below it the reference pipeline runs, and agrees.
  EXPECT_NE(run({"solve", sc, "--budget", "4097", "--algorithm", "vi"})
                .err.find("--budget 4097: the reference"),
            std::string::npos);
  const auto below = json_of(run({"solve", sc, "--budget", "1000", "--algorithm", "vi", "--json"}));
  EXPECT_EQ(below["value"], 7);
}

// The exit-code matrix: every subcommand's 0 / 1 / 2 / 3 as its --help says (each help ends
// with its own codes), and a time or memory limit hit in game / export / play / dfa is
// exit 1 with nothing written.
TEST(TrustExitCodes, EverySubcommand) {
  const ScratchDir dir("exit");
  const std::string win = src("examples/tests/games/minmax-2.json");
  const std::string lose = src("examples/tests/games/minmax-1.json");
  std::string lines;
  for (int i = 0; i < 40; ++i) lines += "1\n";
  const std::string answers = dir.file("answers.txt", lines);
  const std::string strategy = dir / "strategy.json";
  ASSERT_EQ(run({"solve", win, "--strategy-out", strategy}).code, 0);
  struct Case {
    std::vector<std::string> args;
    int code;
  };
  const std::vector<Case> cases = {
      {{"solve", win}, 0},
      {{"solve", lose}, 2},
      {{"solve", win, "--rollout", "adversarial", "--max-steps", "1"}, 3},
      {{"solve", win, "--objective", "nope"}, 1},
      {{"game", win}, 0},
      {{"game", dir / "missing.json"}, 1},
      {{"export", win, "--out", dir / "m.prism"}, 0},
      {{"export", win, "--format", "nope"}, 1},
      {{"play", win, "--script", answers}, 0},
      {{"play", lose, "--script", answers}, 2},
      {{"play", win, "--script", dir / "missing.txt"}, 1},
      {{"dfa", "F(a)"}, 0},
      {{"dfa", "F(("}, 1},
      {{"view", strategy, "-o", dir / "v.html", "--no-graph"}, 0},
      {{"view", win, "-o", dir / "w.html"}, 1},
      {{"generate", "--out", dir / "gen", "--boxes", "1", "--robot-locations", "2",
        "--human-locations", "2", "--seed", "1"},
       0},
      {{"generate", "--out", dir / "gen2", "--boxes", "0", "--robot-locations", "2",
        "--human-locations", "2", "--seed", "1"},
       1},
      {{"analyze", win, "--max-human-bound", "1"}, 0},
      {{"analyze", win, "--timeout", "nan"}, 1},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    EXPECT_EQ(r.code, c.code) << cmd << "\n" << r.out << r.err;
  }
  // Each help ends with its own exit codes (dfa, view, generate said solve's before).
  for (const char* sub : {"game", "export", "dfa", "view", "generate", "analyze"}) {
    const Result h = run({sub, "--help"});
    EXPECT_NE(h.out.find("Exit codes: 0 success, 1 error."), std::string::npos) << sub;
    EXPECT_EQ(h.out.find("3 a printed play"), std::string::npos) << sub;
  }
  EXPECT_NE(run({"solve", "--help"}).out.find("2 no winning strategy, 3 a printed play"),
            std::string::npos);
  EXPECT_NE(run({"play", "--help"}).out.find("2 no winning strategy (nothing to play)"),
            std::string::npos);
  // Limits: exit 1, the limit named, no output file.
  for (const std::string limit : {"--timeout", "--memory-limit"}) {
    const std::string value = limit == "--timeout" ? "0.000001" : "1";
    const std::vector<Case> limited = {
        {{"game", win, limit, value}, 1},
        {{"export", win, "--out", dir / "l.prism", limit, value}, 1},
        {{"play", win, "--script", answers, "--record", dir / "l.json", limit, value}, 1},
        {{"dfa", "G(a -> X(b U (c & X(d U e))))", limit, value}, 1},
    };
    for (const auto& c : limited) {
      const Result r = run(c.args);
      EXPECT_EQ(r.code, 1) << c.args[0] << " " << limit << "\n" << r.out << r.err;
      EXPECT_NE(r.err.find(limit == "--timeout" ? "time limit reached" : "--memory-limit"),
                std::string::npos)
          << c.args[0] << " " << limit << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "l.prism")) << limit;
    EXPECT_FALSE(fs::exists(dir / "l.json")) << limit;
  }
}

/// sha256 of a file, by coreutils' sha256sum (an independent implementation).
std::string sha256(const std::string& path) {
  const std::string cmd = "sha256sum " + quote(path);
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "";
  char buf[65] = {};
  const std::size_t n = std::fread(buf, 1, 64, p);
  ::pclose(p);
  return std::string(buf, n);
}

// `generate --seed` is pinned: the same arguments give byte-identical files, and these
// exact files (their sha256) on every machine, so a change of the generator's output is a
// visible change of this test.
TEST(TrustGolden, GenerateSeedIsPinnedBySha256) {
  const ScratchDir dir("gen");
  auto gen = [&](const std::string& out, const char* seed) {
    return run({"generate", "--out", dir / out, "--boxes", "2", "--robot-locations", "3",
                "--human-locations", "2", "--seed", seed});
  };
  ASSERT_EQ(gen("a", "7").code, 0);
  ASSERT_EQ(gen("b", "7").code, 0);
  ASSERT_EQ(gen("c", "8").code, 0);
  EXPECT_EQ(sha256(dir / "a/problem.pddl"),
            "4916c7752d668e6933b5493165232322f8c8e16cbd73096fc81d7cb5fdfe6bcb");
  EXPECT_EQ(sha256(dir / "a/scenario.json"),
            "bbf34cf40b0cb19eb8db9a75d9042274064f0ae448459dcb57a373f003d9a8c8");
  EXPECT_EQ(sha256(dir / "b/problem.pddl"), sha256(dir / "a/problem.pddl"));
  EXPECT_EQ(sha256(dir / "b/scenario.json"), sha256(dir / "a/scenario.json"));
  EXPECT_NE(sha256(dir / "c/problem.pddl"), sha256(dir / "a/problem.pddl"));
}

// The text report: the engine's ~25 counters only with --stats (always in --json); with
// --rollout adversarial --explain the worst-case play is the rollout, printed once.
TEST(TrustMessages, StatsOnlyWithStatsAndTheWorstCaseOnce) {
  const std::string sc = src("examples/tests/games/minmax-2.json");
  const Result plain = run({"solve", sc, "--engine", "symbolic"});
  EXPECT_EQ(plain.out.find("stats:"), std::string::npos) << plain.out;
  const Result with = run({"solve", sc, "--engine", "symbolic", "--stats"});
  EXPECT_NE(with.out.find("stats:       "), std::string::npos) << with.out;
  EXPECT_TRUE(json_of(run({"solve", sc, "--engine", "symbolic", "--json"}))["stats"].is_object());
  const Result both = run({"solve", sc, "--rollout", "adversarial", "--explain"});
  ASSERT_EQ(both.code, 0) << both.err;
  std::size_t plays = 0;
  for (std::size_t at = both.out.find("step 1: "); at != std::string::npos;
       at = both.out.find("step 1: ", at + 1))
    ++plays;
  EXPECT_EQ(plays, 1u) << both.out;
  EXPECT_NE(both.out.find("worst case (the adversarial human): the rollout above\n"
                          "interventions that raise its cost:\n  step 5: the human plays "
                          "human-move(b1,l7,l6): remaining cost 4 instead of 0 (+4)"),
            std::string::npos)
      << both.out;
  // Another policy: the worst case is its own play, printed.
  const Result coop = run({"solve", sc, "--rollout", "pass", "--explain"});
  EXPECT_NE(coop.out.find("worst case (the adversarial human):\ninitial "), std::string::npos)
      << coop.out;
}

// play --choose-robot takes an action's name as well as its number (spaces ignored), and
// a name that is not listed is "not a choice here".
TEST(TrustMessages, ChooseRobotByName) {
  const ScratchDir dir("choose");
  const std::string sc = src("examples/tests/games/minmax-2.json");
  auto play = [&](const std::string& first, const std::string& rec) {
    const std::string script = dir.file(rec + ".txt", first + "\n1\nq\n");
    const Result r = run({"play", sc, "--choose-robot", "--script", script, "--record", dir / rec});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    return r;
  };
  play("2", "by_number.json");
  const auto by_number = nlohmann::json::parse(quasar::test::read_file(dir / "by_number.json"));
  ASSERT_EQ(by_number["steps"].size(), 1u);
  std::string name = by_number["steps"][0]["robot"]["name"].get<std::string>();
  ASSERT_NE(name.find(','), std::string::npos) << name;
  name.insert(name.find(',') + 1, " ");  // "transit(b0, l0,else)"
  play(name, "by_name.json");
  const auto by_name = nlohmann::json::parse(quasar::test::read_file(dir / "by_name.json"));
  EXPECT_EQ(by_name["steps"], by_number["steps"]);
  const Result bad = play("transit(zz)", "bad.json");
  EXPECT_NE(bad.out.find("'transit(zz)' is not a choice here"), std::string::npos) << bad.out;
}

// What a memory-kind error says: an allocation that fails under --memory-limit is "memory
// limit reached" naming the limit (never "out of memory": the DD store said "memory limit
// reached: out of memory growing the unique table"); without --memory-limit no message says
// "memory limit" (a state count or a budget over its limit is a "size limit"); a bad value is
// the option's range, not a 300-digit number.
TEST(TrustMessages, MemoryLimitMessagesNameTheLimit) {
  ::setenv("ASAN_OPTIONS", "allocator_may_return_null=1", 1);
  const std::string big = src("examples/iros23/varying_boxes/p03.json");
  const std::string game = src("examples/tests/games/minmax-2.json");
  for (const char* engine : {"explicit", "symbolic"}) {
    const Result r = run({"solve", big, "--engine", engine, "--memory-limit", "40"});
    EXPECT_EQ(r.code, 1) << engine << ": " << r.err;
    EXPECT_NE(r.err.find("quasar: memory limit reached (--memory-limit 40 MiB): an allocation "
                         "failed"),
              std::string::npos)
        << engine << ": " << r.err;
    EXPECT_EQ(r.err.find("out of memory"), std::string::npos) << engine << ": " << r.err;
    const auto j = json_of(run({"solve", big, "--engine", engine, "--memory-limit=40", "--json"}));
    EXPECT_EQ(j["error"]["kind"], "memory_limit") << j;
  }
  ::unsetenv("ASAN_OPTIONS");
  // Limits that are not --memory-limit, with and without it given.
  for (const bool given : {false, true}) {
    std::vector<std::vector<std::string>> runs = {
        {"game", game, "--max-states", "2"},
        {"solve", game, "--objective", "regret", "--algorithm", "vi", "--budget", "5000"},
        {"solve", game, "--objective", "regret", "--engine", "symbolic", "--budget", "5000"}};
    for (auto& args : runs) {
      if (given) args.insert(args.end(), {"--memory-limit", "3000"});
      const Result r = run(args);
      EXPECT_EQ(r.code, 1) << args[1] << r.err;
      EXPECT_EQ(r.err.find("memory limit"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("out of memory"), std::string::npos) << r.err;
    }
  }
  EXPECT_NE(run({"game", game, "--max-states", "2"})
                .err.find("quasar: size limit reached: game exploration exceeded 2 states"),
            std::string::npos);
  for (const char* sub : {"solve", "game", "export", "play"}) {
    const Result r = run({sub, game, "--memory-limit", "0"});
    EXPECT_EQ(r.code, 1) << sub;
    EXPECT_NE(r.err.find("--memory-limit: an integer from 1..1099511627776 is needed, got '0'"),
              std::string::npos)
        << sub << ": " << r.err;
  }
}

// An atom with arguments in a formula: a comma outside quotes says to quote the atom, and
// arguments separated by a blank are named as written (it said "no ground atom is spelled
// 'on(b0l1)'", a spelling the user never wrote).
TEST(TrustMessages, AtomSpellingsAreNamedAsWritten) {
  const std::string game = src("examples/tests/games/minmax-2.json");
  const Result comma = run({"solve", game, "--task", "F(on(b0,l1))"});
  EXPECT_EQ(comma.code, 1);
  EXPECT_NE(comma.err.find("unexpected character ',' (an atom with arguments is one "
                           "proposition: quote it, \"on(b0,l1)\")"),
            std::string::npos)
      << comma.err;
  const Result blank = run({"solve", game, "--task", "F(\"on(b0 l1)\")"});
  EXPECT_EQ(blank.code, 1);
  EXPECT_EQ(blank.err.find("on(b0l1)"), std::string::npos) << blank.err;
  EXPECT_NE(blank.err.find("unknown atomic proposition 'on(b0 l1)': arguments are separated by "
                           "commas (\"on(b0,l1)\")"),
            std::string::npos)
      << blank.err;
  // The PDDL spelling and blanks around the commas still name the atom.
  const Result pddl =
      run({"solve", game, "--task", "F(\"(on b0 l1)\" & XF(\"on( b1 , l7 )\"))", "--json"});
  EXPECT_EQ(json_of(pddl).value("value", -1), 9) << pddl.err;
}

// The ARIA LAB scenarios' "expect" values are quasar's own (the reference did not run
// them: REFERENCE-SEMANTICS.md §8.3). Each is re-derived by a second path: the demo by the
// reference pipeline (--algorithm vi: G^u and G^br unrolled) instead of the scenario's
// `fast`, the five-box world (where vi takes ~50 s) by the independent regret checker
// (--verify: the strategy replayed against every human behaviour, optimality certified on
// G^br).
TEST(TrustGolden, AriaExpectValuesRederived) {
  const auto demo =
      json_of(run({"solve", src("examples/aria-lab/demo.json"), "--algorithm", "vi", "--json"}));
  EXPECT_EQ(demo["algorithm"], "vi");
  EXPECT_EQ(demo["value"], 5);
  EXPECT_EQ(demo["min_budget"], 19);
  EXPECT_EQ(demo["budget"], 24);
  const auto lab =
      json_of(run({"solve", src("examples/aria-lab/scenario.json"), "--verify", "--json"}));
  EXPECT_EQ(lab["value"], 12);
  EXPECT_EQ(lab["min_budget"], 28);
  EXPECT_EQ(lab["budget"], 35);
  EXPECT_EQ(lab["verified"], true) << lab;
  EXPECT_NE(lab.value("verify_message", "").find("regret 12 on every human behaviour"),
            std::string::npos)
      << lab;
  const auto sc =
      nlohmann::json::parse(quasar::test::read_file(src("examples/aria-lab/scenario.json")));
  EXPECT_EQ(sc["expect"], (nlohmann::json{{"value", 12}, {"min_budget", 28}, {"budget", 35}}));
  const auto dm =
      nlohmann::json::parse(quasar::test::read_file(src("examples/aria-lab/demo.json")));
  EXPECT_EQ(dm["expect"], (nlohmann::json{{"value", 5}}));
}

}  // namespace
