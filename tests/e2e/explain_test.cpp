// End-to-end tests of lost-game explanations: `solve` text and --json ("explanation"),
// the counter-strategy file ("format", "witness_play") and `quasar view` of it, `--html` of
// a lost game, and the replay page's marks in headless Chromium; `quasar analyze`.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tests/common/cli_run.hpp"
#include "tests/common/scratch.hpp"

namespace fs = std::filesystem;

namespace {

using quasar::test::read_file;
using quasar::test::ScratchDir;

using namespace quasar::test;

const std::string kBlockable = "examples/explain/blockable.json";

TEST(ExplainCli, TextNamesDeadStepMovesBoundAndConjunct) {
  const Result r = run({"solve", src(kBlockable), "--explain"});
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* want :
       {"4: robot release(b0,l0), human human-move(b1,l6,l7)  [matters",
        "-> [ready(l0) on(b0,l0) on(b1,l7)] (DFA 1)", "the task is dead after step 4",
        "dead step:        4", "moves that matter: step 4",
        "largest human bound K the robot wins: 0 (--human-bound 0 is winnable, 1 is not)",
        "blockable conjuncts: G !p17 (without it the task is winnable)"})
    EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n" << r.out;
  // The bound it names is the truth: K = 0 wins, K = 1 loses.
  EXPECT_EQ(run({"solve", src(kBlockable), "--human-bound", "0"}).code, 0);
  EXPECT_EQ(run({"solve", src(kBlockable), "--human-bound", "1"}).code, 2);
  // Without the conjunct the task is winnable, without the other it is not.
  EXPECT_EQ(run({"solve", src(kBlockable), "--task", "F(p00)"}).code, 0);
  EXPECT_EQ(run({"solve", src(kBlockable), "--task", "G(!p17)"}).code, 2);
}

TEST(ExplainCli, JsonExplanationOnBothEngines) {
  nlohmann::json first;
  for (const char* engine : {"explicit", "symbolic"}) {
    SCOPED_TRACE(engine);
    const Result r = run({"solve", src(kBlockable), "--explain", "--json", "--engine", engine});
    EXPECT_EQ(r.code, 2) << r.err;
    const auto j = json_of(r);
    ASSERT_TRUE(j.contains("explanation")) << r.out;
    const auto& e = j["explanation"];
    EXPECT_EQ(e["dead_step"], 4);
    EXPECT_EQ(e["moves_that_matter"], nlohmann::json::array({4}));
    EXPECT_EQ(e["largest_realizable_bound"], 0);
    EXPECT_EQ(e["blockable_conjuncts"], nlohmann::json::array({"G !p17"}));
    EXPECT_EQ(e["witness"]["end"], "dead");
    EXPECT_EQ(e["witness"]["steps"].size(), 4u);
    EXPECT_EQ(e["witness"]["steps"][3]["after"]["dfa"], 1);
    if (first.is_null())
      first = e;
    else
      EXPECT_EQ(e, first);
  }
  // Without --explain the conjuncts are not re-solved.
  const auto j = json_of(run({"solve", src(kBlockable), "--json"}));
  EXPECT_TRUE(j["explanation"]["blockable_conjuncts"].is_null());
  EXPECT_EQ(j["explanation"]["dead_step"], 4);
  // The loop world: no dead step, every bound, a loop back to position 1.
  const auto l = json_of(run({"solve", src("examples/explain/loop.json"), "--json"}));
  EXPECT_TRUE(l["explanation"]["dead_step"].is_null());
  EXPECT_EQ(l["explanation"]["largest_realizable_bound"], "every");
  EXPECT_EQ(l["explanation"]["witness"]["end"], "loop");
  EXPECT_EQ(l["explanation"]["witness"]["loop_to"], 1);
  for (const char* k : {"2", "5"})
    EXPECT_EQ(run({"solve", src("examples/explain/loop.json"), "--human-bound", k}).code, 0) << k;
}

TEST(ExplainCli, LostRegretGameIsExplainedToo) {
  const Result r = run({"solve", src(kBlockable), "--objective", "regret", "--json"});
  EXPECT_EQ(r.code, 2) << r.err;
  const auto j = json_of(r);
  ASSERT_TRUE(j.contains("explanation")) << r.out;
  EXPECT_EQ(j["explanation"]["dead_step"], 4);
  EXPECT_EQ(j["explanation"]["largest_realizable_bound"], 0);
  const Result t = run({"solve", src(kBlockable), "--objective", "regret"});
  EXPECT_NE(t.out.find("dead step:        4"), std::string::npos) << t.out;
}

TEST(ExplainCli, CounterStrategyFileIsViewable) {
  ScratchDir d{"explain"};
  const std::string h = d / "h.json", page = d / "page.html", replay = d / "replay.html";
  const Result r = run({"solve", src(kBlockable), "--strategy-out", h, "--html", replay});
  EXPECT_EQ(r.code, 2) << r.err;
  const auto j = nlohmann::json::parse(read_file(h));
  EXPECT_EQ(j["format"], "quasar-counter-strategy/1");
  EXPECT_EQ(j["player"], "human");
  EXPECT_EQ(j["explanation"]["dead_step"], 4);
  EXPECT_EQ(j["witness_play"]["format"], "quasar-play");
  EXPECT_EQ(j["witness_play"]["steps"][3]["matters"], true);
  const Result v = run({"view", h, "-o", page});
  ASSERT_EQ(v.code, 0) << v.err;
  const std::string html = read_file(page);
  EXPECT_NE(html.find("\"moves_that_matter\":[4]"), std::string::npos);
  EXPECT_NE(html.find("id=\"why\""), std::string::npos);
  // solve --html of a lost game is the same page.
  EXPECT_EQ(read_file(replay), html);
  // A broken witness inside the file is an input error naming the file, nothing written.
  auto bad = j;
  bad["witness_play"].erase("steps");
  const std::string b = d / "bad.json";
  std::ofstream(b) << bad.dump();
  const Result e = run({"view", b, "-o", d / "bad.html"});
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find("bad.json"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(d / "bad.html"));
}

TEST(ExplainCli, ReplayPageMarksInHeadlessChromium) {
  std::string chromium;
  for (const char* c : {"chromium", "chromium-browser", "google-chrome"})
    if (std::system(("command -v " + std::string(c) + " >/dev/null 2>&1").c_str()) == 0) {
      chromium = c;
      break;
    }
  ASSERT_FALSE(chromium.empty()) << "chromium is missing: scripts/install-deps.sh installs it";
  ScratchDir d{"explain"};
  const std::string page = d / "page.html", dom = d / "dom.html", log = d / "log.txt";
  ASSERT_EQ(run({"solve", src(kBlockable), "--explain", "--html", page}).code, 2);
  const std::string cmd = chromium +
                          " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" +
                          quote(d / "profile") + " --enable-logging=stderr --v=0 --dump-dom " +
                          quote("file://" + page) + " >" + quote(dom) + " 2>" + quote(log);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(log);
  const std::string t = read_file(dom);
  EXPECT_NE(t.find("<pre id=\"errors\"></pre>"), std::string::npos) << "page errors";
  EXPECT_NE(t.find("the task is dead after step 4"), std::string::npos) << t;
  EXPECT_NE(t.find("human moves that matter: step 4"), std::string::npos);
  EXPECT_NE(t.find("blockable conjuncts: G !p17"), std::string::npos);
  // Row 4 (the fifth row: row 0 is the initial state) carries both marks.
  const std::regex row("<tr[^>]*class=\"[^\"]*matters dead\"[^>]*><td>4</td>");
  EXPECT_TRUE(std::regex_search(t, row)) << t;
  EXPECT_NE(t.find("<td>matters, task dead</td>"), std::string::npos);
}

}  // namespace

namespace {

using namespace quasar::test;

TEST(AnalyzeCli, JsonAndTable) {
  const Result r = run(
      {"analyze", src("examples/tests/games/minmax-2.json"), "--json", "--max-human-bound", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = json_of(r);
  for (const char* k : {"by_human_bound", "by_budget", "by_goal"}) EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_EQ(j["by_human_bound"].size(), 3u);
  EXPECT_EQ(j["by_human_bound"][2],
            (nlohmann::json{{"human_bound", 2}, {"min_budget", 9}, {"coop_value", 5}}));
  // Each point is what `solve` says for it.
  for (const auto& p : j["by_human_bound"]) {
    const std::string k = p["human_bound"].dump();
    const auto m = json_of(
        run({"solve", src("examples/tests/games/minmax-2.json"), "--human-bound", k, "--json"}));
    EXPECT_EQ(p["min_budget"], m["value"]) << k;
    const auto c = json_of(run({"solve", src("examples/tests/games/minmax-2.json"), "--human-bound",
                                k, "--objective", "coop", "--json"}));
    EXPECT_EQ(p["coop_value"], c["value"]) << k;
  }
  const auto b0 = j["by_budget"][0];
  EXPECT_EQ(b0["budget"], 9);
  const auto reg = json_of(run({"solve", src("examples/tests/games/minmax-2.json"), "--objective",
                                "regret", "--budget", "9", "--json"}));
  EXPECT_EQ(b0["regret"], reg["value"]);
  const Result t = run({"analyze", src("examples/explain/blockable.json")});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("by human bound K:"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("none (no winning strategy, so no budget)"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("4           F p00"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("inf         the whole task: F(p00) & G(!p17)"), std::string::npos);
  // Bad input: a clear error, exit 1.
  const Result e = run({"analyze", src("examples/explain/blockable.json"), "--timeout", "0"});
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find("--timeout"), std::string::npos) << e.err;
}

TEST(AnalyzeCli, HtmlPageHasTheTablesAndPlots) {
  ScratchDir d{"analyze-page"};
  const std::string page = d / "what-if.html";
  const Result r = run({"analyze", src("examples/tests/games/minmax-2.json"), "--max-human-bound",
                        "3", "--html", page, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h = quasar::test::read_file(page);
  // One row per point, with the values of the JSON; the default budget marked.
  EXPECT_NE(h.find("<tr><td>1</td><td>9</td><td>5</td></tr>"), std::string::npos) << h;
  EXPECT_NE(h.find("<tr class=\"default\"><td>12</td><td>4 (the default budget)</td></tr>"),
            std::string::npos);
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n') > 10, true);
  const auto svgs = [&] {
    std::size_t n = 0;
    for (auto p = h.find("<svg"); p != std::string::npos; p = h.find("<svg", p + 1)) ++n;
    return n;
  }();
  EXPECT_EQ(svgs, 2u);
  EXPECT_EQ(h.find("<script"), std::string::npos);  // static: nothing can fail in a browser
  // A lost game: no budget table, the infinite min budget shown as such.
  const Result l = run({"analyze", src("examples/explain/blockable.json"), "--html", page});
  ASSERT_EQ(l.code, 0) << l.err;
  const std::string lost = quasar::test::read_file(page);
  EXPECT_NE(lost.find("None: no winning strategy, so no budget."), std::string::npos);
  EXPECT_NE(lost.find("<td>&infin;</td><td class=\"goal\">the whole task: F(p00) &amp; G(!p17)"),
            std::string::npos)
      << lost;
  // --html with --shard is refused (a shard is not the whole sweep).
  EXPECT_EQ(
      run({"analyze", src("examples/explain/blockable.json"), "--shard", "0/2", "--html", page})
          .code,
      1);
}

TEST(AnalyzeCli, JobsFileRunByGnuParallelMergesToTheSerialResult) {
  // GNU parallel is installed by scripts/install-deps.sh; a machine without it fails here
  // (the test must not pass without running the jobs).
  ASSERT_EQ(std::system("parallel --version >/dev/null 2>&1"), 0) << "GNU parallel is missing";
  ScratchDir d{"shards"};
  const std::string world = src("examples/tests/games/minmax-arch1.json");
  const Result serial = run({"analyze", world, "--max-human-bound", "2", "--json"});
  ASSERT_EQ(serial.code, 0) << serial.err;
  const std::string jobs = d / "jobs.txt";
  const Result w =
      run({"analyze", world, "--max-human-bound", "2", "--jobs-file", jobs, "--shards", "3"});
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_NE(w.err.find("parallel < " + jobs), std::string::npos) << w.err;
  const std::string lines = quasar::test::read_file(jobs);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 3) << lines;
  EXPECT_NE(lines.find("--shard 2/3"), std::string::npos) << lines;
  ASSERT_EQ(std::system(("parallel --will-cite -j2 < " + quote(jobs)).c_str()), 0) << lines;
  std::vector<std::string> merge{"analyze", "--json", "--merge"};
  for (int i = 0; i < 3; ++i)
    merge.push_back(d / ("jobs.shard-" + std::to_string(i) + "-of-3.json"));
  const Result m = run(merge);
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(json_of(m), json_of(serial));
  // One shard missing: a clear error, exit 1 (with --json, the error object on stdout).
  merge.pop_back();
  const Result missing = run(merge);
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(json_of(missing)["error"]["message"], "--merge: shard 2/3 is missing") << missing.out;
  const Result bad = run({"analyze", world, "--shard", "3/3"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--shard '3/3'"), std::string::npos) << bad.err;
}

}  // namespace

namespace {

using namespace quasar::test;

TEST(PlayCli, QuestionMarkSaysWhichResponsesMatter) {
  ScratchDir d{"explain"};
  const std::string script = d / "s.txt";
  std::ofstream(script) << "?\nq\n";
  // loop.json's cooperative play: the robot heads for b0; passing leaves 3 to go, moving
  // b0 away 4 (one more transit).
  const Result r =
      run({"play", src("examples/explain/loop.json"), "--objective", "coop", "--script", script});
  EXPECT_NE(r.out.find("which responses matter"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("1) pass: does not matter"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2) human-move(b0,l6,l7): matters: +1"), std::string::npos) << r.out;
}

}  // namespace
