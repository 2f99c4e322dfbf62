// Issue 20, "silent model changes" and "limits that hold": a hostile-case table (each case
// a clear error naming the option or key, exit 1, nothing on stdout; or the documented
// warning), the world's warnings printed and listed by every subcommand that builds the
// world, time limits read one way everywhere, and plays that would never end.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

/// Source file `rel` with `from` replaced by `to` (every occurrence), as `name` in `dir`.
std::string patched(const ScratchDir& dir, const std::string& rel, const std::string& name,
                    const std::string& from, const std::string& to) {
  std::string text = read_file(src(rel));
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return dir.file(name, text);
}

std::string patched_domain(const ScratchDir& dir, const std::string& from, const std::string& to) {
  return patched(dir, "domains/franka-hri.pddl", "domain.pddl", from, to);
}

/// The games' problem, naming the shipped domain (the reference's copy names the
/// reference's domain, which quasar warns about).
std::string games_problem(const ScratchDir& dir) {
  return patched(dir, "examples/tests/games/problem.pddl", "problem.pddl",
                 "dynamic_franka_box_world", "franka-hri");
}

/// minmax-2 (value 9) as a scenario file whose text is `body` spliced into its object.
std::string scenario_text(const std::string& extra) {
  return "{\"domain\": \"" + src("domains/franka-hri.pddl") + "\", \"problem\": \"" +
         src("examples/tests/games/problem.pddl") +
         "\", \"task\": \"F(p01 & XF(p17))\", \"alias_pij\": true, \"weight\": 1" + extra + "}";
}

struct Case {
  const char* what;
  std::vector<std::string> args;  // "@S" = a scenario with `extra` spliced in
  const char* extra;
  int code;
  const char* fragment;  // in stderr
};

TEST(HostileSilent, Table) {
  const std::string game = src("examples/tests/games/minmax-2.json");
  const Case cases[] = {
      // a human rule that matches nothing would give every action to the robot
      {"human action that names nothing",
       {"solve", game, "--human-action", "nonexistent"},
       "",
       1,
       "the human action 'nonexistent' (--human-action"},
      {"human prefix that matches nothing",
       {"solve", game, "--human-prefix", "zzz"},
       "",
       1,
       "the human prefix 'zzz' (--human-prefix"},
      {"scenario human names nothing",
       {"solve", "@S"},
       R"js(, "human": {"names": ["nobody"]})js",
       1,
       "the human action 'nobody'"},
      {"play: human prefix matches nothing",
       {"play", game, "--human-prefix", "zzz"},
       "",
       1,
       "the human prefix 'zzz'"},
      // scenario keys
      {"unknown nested human key",
       {"solve", "@S"},
       R"js(, "human": {"prefix": ["human"]})js",
       1,
       "unknown scenario key \"human.prefix\" (did you mean \"prefixes\"?)"},
      {"misspelt top-level key",
       {"solve", "@S"},
       R"js(, "alias": {"a": "on(b0,l1)"})js",
       1,
       "unknown scenario key \"alias\" (did you mean \"aliases\"?)"},
      {"unknown expect key",
       {"solve", "@S"},
       R"js(, "expect": {"valeu": 9})js",
       1,
       "unknown scenario key \"expect.valeu\" (did you mean \"value\"?)"},
      {"duplicate key", {"solve", "@S"}, R"js(, "weight": 2)js", 1, "duplicate key \"weight\""},
      {"empty alias name",
       {"solve", "@S"},
       R"js(, "aliases": {"": "on(b0,l1)"})js",
       1,
       "alias name ''"},
      {"alias name with a blank",
       {"solve", "@S"},
       R"js(, "aliases": {"a b": "on(b0,l1)"})js",
       1,
       "alias name 'a b'"},
      {"alias that overrides alias_pij",
       {"solve", "@S"},
       R"js(, "aliases": {"p01": "on(b1,l7)"})js",
       1,
       "redefines 'p01=on(b0,l1)' of alias_pij"},
      {"label of no object",
       {"solve", "@S"},
       R"js(, "labels": {"b9": "A"})js",
       1,
       "\"labels\": \"b9\" is not an object of the problem"},
      {"misspelt domain key",
       {"solve", "@S"},
       R"js(, "domian": "")js",
       1,
       "did you mean \"domain\"?"},
      {"weight above 2^53",
       {"solve", game, "--weight", "1152921504606846976"},
       "",
       1,
       "at most 2^53"},
      {"scenario budget named as the file's",
       {"solve", "@S"},
       R"js(, "objective": "regret", "budget": 7)js",
       1,
       "\"budget\" ("},
      // integer options that wrapped or saturated
      {"negative seed", {"solve", game, "--rollout", "random", "--seed", "-1"}, "", 1, "--seed"},
      {"negative node limit",
       {"solve", game, "--engine", "symbolic", "--node-limit", "-1"},
       "",
       1,
       "--node-limit"},
      {"max-states 0", {"game", game, "--max-states", "0"}, "", 1, "--max-states"},
      {"max-states -1", {"game", game, "--max-states", "-1"}, "", 1, "--max-states"},
      {"empty budget", {"solve", game, "--objective", "regret", "--budget", ""}, "", 1, "--budget"},
      {"huge budget",
       {"solve", game, "--objective", "regret", "--budget", "9223372036854775808"},
       "",
       1,
       "--budget: an integer from 0..2147483647"},
      {"empty reg-factor",
       {"solve", game, "--objective", "regret", "--reg-factor", ""},
       "",
       1,
       "--reg-factor: empty value"},
      {"negative human bound", {"solve", game, "--human-bound", "-1"}, "", 1, "--human-bound"},
      // options that did nothing
      {"count-graphs without regret",
       {"solve", game, "--count-graphs"},
       "",
       1,
       "--count-graphs counts the regret graphs"},
      {"utility-zero-code with the explicit engine",
       {"solve", game, "--objective", "regret", "--utility-zero-code"},
       "",
       1,
       "--utility-zero-code applies to --objective regret --engine symbolic only"},
      {"count-graphs with vi is redundant",
       {"solve", game, "--objective", "regret", "--algorithm", "vi", "--count-graphs"},
       "",
       0,
       "warning: --count-graphs is redundant with --algorithm vi"},
      // durations
      {"nan timeout", {"solve", game, "--timeout", "nan"}, "", 1, "--timeout must be a finite"},
      {"inf timeout", {"export", game, "--timeout", "inf"}, "", 1, "--timeout must be a finite"},
      {"zero timeout", {"dfa", "F(a)", "--timeout", "0"}, "", 1, "--timeout must be a finite"},
      {"negative timeout", {"game", game, "--timeout", "-2"}, "", 1, "--timeout must be a finite"},
      {"empty timeout", {"play", game, "--timeout", ""}, "", 1, "--timeout must be a number"},
      {"huge timeout", {"solve", game, "--timeout", "1e19"}, "", 0, ""},
      {"timeout 1e10", {"game", game, "--timeout", "1e10"}, "", 0, ""},
      {"timeout INT64_MAX", {"export", game, "--timeout", "9223372036854775807"}, "", 0, ""},
      {"timeout 1e400", {"dfa", "F(a)", "--timeout", "1e400"}, "", 0, ""},
      {"play takes --memory-limit",
       {"play", game, "--memory-limit", "0"},
       "",
       1,
       "--memory-limit: an integer from 1.."},
      // inputs that never end
      {"scenario from /dev/zero", {"solve", "/dev/zero"}, "", 1, "not a regular file"},
      {"problem from /dev/zero",
       {"solve", "--problem", "/dev/zero", "--task", "F(a)"},
       "",
       1,
       "not a regular file"},
      {"formula file from /dev/zero", {"dfa", "--file", "/dev/zero"}, "", 1, "not a regular file"},
      // a deterministic play that cycles stops at once (exit 3), whatever --max-steps says
      {"cycling coop rollout",
       {"solve", src("examples/tests/games/coop-2.json"), "--rollout", "adversarial", "--max-steps",
        "4000000000"},
       "",
       3,
       "the play cycles: step 9 is back at the position of step 7"},
  };
  for (const auto& c : cases) {
    ScratchDir dir{"silent"};
    std::vector<std::string> args;
    const std::string s = dir.file("s.json", scenario_text(c.extra));
    for (const auto& a : c.args) args.push_back(a == "@S" ? s : a);
    const Result r = run(args, "/dev/null");
    EXPECT_EQ(r.code, c.code) << c.what << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos)
        << c.what << ": expected '" << c.fragment << "' in stderr\nstderr: " << r.err;
    if (c.code == 1) {
      EXPECT_TRUE(r.out.empty()) << c.what << ": " << r.out;
    }
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << c.what << ": " << r.err;
  }
}

// "domain": "" names no file (it used to mean the scenario's folder or the default).
TEST(HostileSilent, EmptyDomainIsAnError) {
  ScratchDir dir{"silent"};
  const std::string s =
      dir.file("s.json", "{\"domain\": \"\", \"problem\": \"p.pddl\", \"task\": \"F(a)\"}");
  const Result r = run({"solve", s});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(s + ":1:2: \"domain\" is empty"), std::string::npos) << r.err;
}

// Unknown and duplicate keys are located (file:line:column).
TEST(HostileSilent, KeyErrorsAreLocated) {
  ScratchDir dir{"silent"};
  const std::string s = dir.file("s.json",
                                 "{\"problem\": \"p.pddl\", \"task\": \"F(a)\",\n"
                                 " \"human\": {\"names\": [],\n   \"prefix\": [\"h\"]}}");
  const Result r = run({"solve", s});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(s + ":3:4: unknown scenario key \"human.prefix\" (did you mean "
                           "\"prefixes\"?)"),
            std::string::npos)
      << r.err;
  const std::string d = dir.file("d.json",
                                 "{\"problem\": \"p.pddl\",\n \"task\": \"F(a)\",\n"
                                 " \"task\": \"F(b)\"}");
  const Result rd = run({"solve", d});
  EXPECT_EQ(rd.code, 1);
  EXPECT_NE(rd.err.find(d + ":3:2: duplicate key \"task\""), std::string::npos) << rd.err;
}

// The world's warnings (no human action; a cost on a human action) are printed by every
// subcommand that builds the world and listed under --json "warnings".
TEST(HostileSilent, WorldWarningsEverywhere) {
  ScratchDir dir{"silent"};
  const std::string nohuman = patched_domain(dir, "human-move", "person-move");
  const std::string problem = games_problem(dir);
  const std::vector<std::string> world = {"--domain", nohuman,  "--problem",
                                          problem,    "--task", "F(\"on(b0,l1)\")"};
  auto with = [&](std::vector<std::string> head) {
    head.insert(head.end(), world.begin(), world.end());
    return head;
  };
  const std::string warning = "warning: no action is the human's";
  for (const auto& args : {with({"solve"}), with({"game"}), with({"export"}),
                           with({"play", "--script", "/dev/null"})}) {
    const Result r = run(args, "/dev/null");
    EXPECT_NE(r.err.find(warning), std::string::npos) << args[0] << ": " << r.err;
    EXPECT_EQ(r.err.find(warning), r.err.rfind(warning)) << args[0] << ": printed twice";
    // With one response (pass) the prompt offers "1", not "1-1".
    if (args[0] == "play") {
      EXPECT_NE(r.out.find("human response (1, u, q, ?, a)> "), std::string::npos) << r.out;
    }
  }
  for (const auto& args : {with({"solve", "--json"}), with({"game", "--json"})}) {
    const auto j = json_of(run(args));
    ASSERT_TRUE(j.contains("warnings")) << args[0];
    ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"];
    EXPECT_NE(j["warnings"][0].get<std::string>().find("no action is the human's"),
              std::string::npos);
  }
  // Lost without a human: the world, not the human, prevents the task (two boxes at l1).
  const Result lost = run({"solve", "--domain", nohuman, "--problem", problem, "--task",
                           "F(\"on(b0,l1)\" & \"on(b1,l1)\")"});
  EXPECT_EQ(lost.code, 2) << lost.err;
  EXPECT_NE(lost.out.find("no play reaches the task (the human has no action here"),
            std::string::npos)
      << lost.out;
  EXPECT_EQ(lost.out.find("the human can always prevent"), std::string::npos) << lost.out;
  // A cost on the human's action: solve says it is ignored.
  const std::string costly = patched_domain(dir, ":effect (and (on ?b ?l2)",
                                            ":effect (and (increase (total-cost) 5) (on ?b ?l2)");
  const auto j = json_of(run({"solve", "--json", "--domain", costly, "--problem", problem, "--task",
                              "F(p01)", "--alias-pij"}));
  ASSERT_EQ(j["warnings"].size(), 1u) << j;
  EXPECT_NE(j["warnings"][0].get<std::string>().find("human action 'human-move' has a cost"),
            std::string::npos);
  // The shipped domain with a problem that names it: an empty list, nothing on stderr.
  const Result ok = run({"solve", "--json", "--domain", src("domains/franka-hri.pddl"), "--problem",
                         problem, "--task", "F(p01)", "--alias-pij"});
  EXPECT_EQ(json_of(ok)["warnings"], nlohmann::json::array());
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
  // The reference's problem names the reference's domain: said by solve as by game.
  const Result ref = run({"solve", src("examples/tests/games/minmax-2.json"), "--json"});
  ASSERT_EQ(json_of(ref)["warnings"].size(), 1u);
  EXPECT_NE(ref.err.find("warning: problem 'dynamic_only_franka_world' names domain "
                         "'dynamic_franka_box_world', used with domain 'franka-hri'"),
            std::string::npos)
      << ref.err;
}

// A FIFO as an input file is refused before it is opened (opening would block).
TEST(HostileSilent, FifoInputIsRefused) {
  ScratchDir dir{"silent"};
  const std::string fifo = (dir.path / "in.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run({"solve", fifo});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
}

// "time limit reached" is said once, not "time limit reached: time limit reached during".
TEST(HostileSilent, TimeLimitMessageOnce) {
  const Result r =
      run({"solve", src("examples/iros23/varying_boxes/p03.json"), "--timeout", "0.001"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("quasar: time limit reached during"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("time limit reached: time limit"), std::string::npos) << r.err;
}

}  // namespace
