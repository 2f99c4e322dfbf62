// End-to-end tests of `quasar play` and `quasar view` (the built binary):
//  - scripted plays (--script) on the §8.1 / §8.2 scenarios assert the printed totals, with
//    bad input and undo in the script;
//  - the real terminal program under tmux (a private tmux server) through a play with a
//    bad input and an undo;
//  - the replay page in headless Chromium: screenshot, and the DOM's step count, box
//    positions at the last step and total cost against the play file; no console output.
// The scripts' answers come from the library's adversarial/cooperative autoplay, mapped to
// the numbers the terminal lists (1 = pass, then the human moves in the game's order).
// GCC 12 reports a false -Wmaybe-uninitialized inside std::regex's std::function when
// this file is built with the sanitizers.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "play/play.hpp"
#include "tests/common/cli_run.hpp"

namespace {

using quasar::test::quote;
using quasar::test::Result;
using quasar::test::run;
using quasar::test::src;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("quasar-play-e2e-" + std::to_string(::getpid()) + "-" + name);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// The answers (1-based response numbers, as the terminal lists them) of the autoplay with
/// `policy` on a scenario, and its total cost.
struct Answers {
  std::vector<std::string> lines;
  std::int64_t total = 0;
  std::size_t first_count = 0;              ///< number of responses listed at the first human turn
  std::optional<quasar::dd::Value> regret;  ///< the play's regret (regret objective)
};

Answers answers(const std::string& scenario, quasar::play::HumanPolicy policy,
                bool regret = false) {
  quasar::io::RunOptions ro;
  ro.verify = false;
  auto sc = quasar::io::load_scenario(scenario);
  if (regret) sc.objective = quasar::synth::Objective::regret;
  auto r = quasar::io::run_pipeline(sc, ro);
  auto model = quasar::io::run_strategy(*r);
  const auto p = quasar::play::autoplay(*model, policy);
  Answers a;
  a.total = p.total_cost();
  a.regret = p.play_regret();
  for (const auto& s : p.steps) {
    const auto resp = model->successors(s.before, s.robot_op);
    if (a.first_count == 0) a.first_count = resp.size();
    for (std::size_t i = 0; i < resp.size(); ++i)
      if (resp[i].human_op == s.human_op) a.lines.push_back(std::to_string(i + 1));
  }
  return a;
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += l + "\n";
  return s;
}

TEST(PlayCli, ScriptedPlaysPrintTheReferenceTotals) {
  using quasar::play::HumanPolicy;
  struct Case {
    const char* file;
    HumanPolicy policy;
    std::int64_t total;  // §8.1 min budget / cooperative value, §8.2 min budget
  };
  const Case cases[] = {{"examples/tests/games/minmax-2.json", HumanPolicy::adversarial, 9},
                        {"examples/tests/games/minmax-4.json", HumanPolicy::adversarial, 4},
                        {"examples/tests/games/coop-3.json", HumanPolicy::cooperative, 10},
                        {"examples/tests/regret/min-budget-f2.json", HumanPolicy::adversarial, 8},
                        {"examples/tests/regret/min-budget-f3.json", HumanPolicy::adversarial, 12},
                        {"examples/tests/regret/issue3-p00.json", HumanPolicy::adversarial, 1}};
  const fs::path dir = temp_dir("scripted");
  for (const auto& c : cases) {
    const Answers a = answers(src(c.file), c.policy);
    ASSERT_EQ(a.total, c.total) << c.file;
    ASSERT_GE(a.lines.size(), 1u);
    // Bad input first (0 and one past the list: the reference's off-by-one), then the first
    // answer, an undo (back to step 1), the first answer again and the rest.
    // (A one-step play ends before an undo could be typed.)
    const bool undo = a.lines.size() > 1;
    std::vector<std::string> script = {"0", std::to_string(a.first_count + 1)};
    if (undo) script.insert(script.end(), {a.lines[0], "u"});
    script.insert(script.end(), a.lines.begin(), a.lines.end());
    const fs::path sf = dir / "script.txt";
    write(sf, join_lines(script));
    const Result r = run({"play", src(c.file), "--script", sf.string()});
    ASSERT_EQ(r.code, 0) << c.file << "\n" << r.out << r.err;
    const std::string done = "task completed after " + std::to_string(a.lines.size()) +
                             (a.lines.size() == 1 ? " step" : " steps") + ": total cost " +
                             std::to_string(c.total) + "\n";
    EXPECT_NE(r.out.find(done), std::string::npos) << c.file << "\n" << r.out;
    EXPECT_NE(r.out.find("'0' is not a choice here: type a number from 1 to " +
                         std::to_string(a.first_count)),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("'" + std::to_string(a.first_count + 1) + "' is not a choice here"),
              std::string::npos);
    if (undo) {
      EXPECT_NE(r.out.find("undone: back to step 1"), std::string::npos) << r.out;
    }
    // The same answers on standard input (a pipe) give the same play.
    write(sf, join_lines(a.lines));
    const Result piped = run({"play", src(c.file)}, sf.string());
    EXPECT_NE(piped.out.find(done), std::string::npos) << piped.out;
  }
  fs::remove_all(dir);
}

TEST(PlayCli, ScriptedRegretPlaysPrintThePlaysRegret) {
  // §8.2: the regret strategy against the worst human: regret 7 (f = 2), 11 (f = 3), 1
  // (issue 3); the play stays within the budget B = ceil(1.25 · min budget).
  struct Case {
    const char* file;
    std::int64_t regret, budget;
  };
  const Case cases[] = {{"examples/tests/regret/min-budget-f2.json", 7, 10},
                        {"examples/tests/regret/min-budget-f3.json", 11, 15},
                        {"examples/tests/regret/issue3.json", 1, 5}};
  const fs::path dir = temp_dir("regret");
  for (const auto& c : cases) {
    const Answers a = answers(src(c.file), quasar::play::HumanPolicy::adversarial, true);
    ASSERT_EQ(a.regret, c.regret) << c.file;
    write(dir / "s.txt", join_lines(a.lines));
    const Result r =
        run({"play", src(c.file), "--objective", "regret", "--script", (dir / "s.txt").string()});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(
        r.out.find("regret " + std::to_string(c.regret) + " (budget " + std::to_string(c.budget)),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("regret of this play: " + std::to_string(c.regret) + "\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("(regret), u 0, b inf"), std::string::npos) << r.out;
    EXPECT_LE(a.total, c.budget);
  }
  fs::remove_all(dir);
}

TEST(PlayCli, RecordViewAndErrors) {
  const fs::path dir = temp_dir("record");
  const std::string sc = src("examples/tests/games/minmax-2.json");
  const Answers a = answers(sc, quasar::play::HumanPolicy::adversarial);
  write(dir / "s.txt", join_lines(a.lines));
  const Result r = run(
      {"play", sc, "--script", (dir / "s.txt").string(), "--record", (dir / "p.json").string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(read(dir / "p.json"));
  EXPECT_EQ(j["format"], "quasar-play");
  EXPECT_EQ(j["total_cost"], 9);
  EXPECT_EQ(j["steps"].size(), a.lines.size());
  EXPECT_TRUE(j["finished"].get<bool>());
  const Result v = run({"view", (dir / "p.json").string(), "-o", (dir / "p.html").string()});
  ASSERT_EQ(v.code, 0) << v.err;
  const std::string html = read(dir / "p.html");
  EXPECT_NE(html.find("id=\"play-data\""), std::string::npos);
  // A strategy file becomes a table page (the graph only when Graphviz is installed).
  ASSERT_EQ(run({"solve", sc, "--strategy-out", (dir / "s.json").string()}).code, 0);
  const Result sv = run({"view", (dir / "s.json").string(), "-o", (dir / "s.html").string()});
  ASSERT_EQ(sv.code, 0) << sv.err;
  const std::string page = read(dir / "s.html");
  EXPECT_NE(page.find("id=\"strategy-data\""), std::string::npos);
  if (sv.err.find("not installed") == std::string::npos &&
      sv.err.find("only up to") == std::string::npos) {
    EXPECT_NE(page.find("<svg"), std::string::npos) << sv.err;
  }
  // Bad files: a clear message naming the file, exit 1, no page written.
  write(dir / "bad.json", "{\"format\": \"quasar-play\", \"steps\": [\n}");
  const Result bad = run({"view", (dir / "bad.json").string(), "-o", (dir / "bad.html").string()});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("bad.json:2:1"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.html"));
  write(dir / "other.json", "{\"x\": 1}");
  const Result other =
      run({"view", (dir / "other.json").string(), "-o", (dir / "o.html").string()});
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.err.find("other.json: no \"format\" key: view reads a play file"),
            std::string::npos)
      << other.err;
  const Result missing = run({"play", sc, "--script", (dir / "nope.txt").string()});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("cannot read script"), std::string::npos);
  // No winning strategy: exit 2, nothing to play.
  const Result lose = run({"play", src("examples/tests/games/minmax-1.json")}, "/dev/null");
  EXPECT_EQ(lose.code, 2);
  EXPECT_NE(lose.out.find("no winning strategy"), std::string::npos);
  fs::remove_all(dir);
}

/// A private tmux server (its own socket), so the test touches no other tmux session.
class Tmux {
 public:
  explicit Tmux(std::string socket) : socket_(std::move(socket)) {}
  ~Tmux() { std::system(("tmux -L " + socket_ + " kill-server 2>/dev/null").c_str()); }
  int cmd(const std::string& args) const {
    return std::system(("tmux -L " + socket_ + " " + args + " >/dev/null 2>&1").c_str());
  }
  std::string capture() const {
    const std::string c = "tmux -L " + socket_ + " capture-pane -p -J -S -3000 -t play";
    std::string out;
    if (FILE* p = ::popen(c.c_str(), "r")) {
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
      ::pclose(p);
    }
    return out;
  }
  /// Waits until the pane shows `text` `count` times (a generous cap, not a timed assertion).
  bool wait_for(const std::string& text, std::size_t count = 1) const {
    for (int i = 0; i < 1200; ++i) {
      const std::string s = capture();
      std::size_t n = 0;
      for (auto at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) ++n;
      if (n >= count) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  void type(const std::string& line) const {
    cmd("send-keys -t play -l " + quote(line));
    cmd("send-keys -t play Enter");
  }

 private:
  std::string socket_;
};

TEST(PlayCli, TerminalSessionUnderTmuxWithUndoAndBadInput) {
  ASSERT_EQ(std::system("command -v tmux >/dev/null 2>&1"), 0)
      << "tmux is missing: scripts/install-deps.sh installs it";
  const std::string sc = src("examples/tests/games/minmax-2.json");
  const Answers a = answers(sc, quasar::play::HumanPolicy::adversarial);
  ASSERT_GE(a.lines.size(), 2u);
  const fs::path dir = temp_dir("tmux");
  const fs::path out = dir / "exit.txt";
  Tmux t("quasar-test-" + std::to_string(::getpid()));
  // The program runs on the pane's terminal; its exit code lands in a file.
  const std::string prog = quote(QUASAR_BINARY) + " play " + quote(sc) + "; echo $? > " +
                           quote(out.string()) + "; sleep 60";
  ASSERT_EQ(t.cmd("new-session -d -s play -x 160 -y 50 " + quote(prog)), 0);
  ASSERT_TRUE(t.wait_for("human response (")) << t.capture();
  t.type(std::to_string(a.first_count + 1));  // one past the list: asked again
  ASSERT_TRUE(t.wait_for("is not a choice here")) << t.capture();
  t.type(a.lines[0]);
  ASSERT_TRUE(t.wait_for("-- step 2 --")) << t.capture();
  t.type("u");
  ASSERT_TRUE(t.wait_for("undone: back to step 1")) << t.capture();
  for (const auto& l : a.lines) t.type(l);
  ASSERT_TRUE(t.wait_for("task completed after")) << t.capture();
  const std::string screen = t.capture();
  EXPECT_NE(screen.find("task completed after " + std::to_string(a.lines.size()) +
                        " steps: total cost 9"),
            std::string::npos)
      << screen;
  for (int i = 0; i < 200 && !fs::exists(out); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(read(out), "0\n");
  fs::remove_all(dir);
}

std::string find_chromium() {
  for (const char* c : {"chromium", "chromium-browser", "google-chrome"})
    if (std::system(("command -v " + std::string(c) + " >/dev/null 2>&1").c_str()) == 0) return c;
  return "";
}

TEST(ViewBrowser, ReplayPageInHeadlessChromium) {
  const std::string chromium = find_chromium();
  ASSERT_FALSE(chromium.empty()) << "chromium is missing: scripts/install-deps.sh installs it";
  const fs::path dir = temp_dir("browser");
  // The ARIA LAB demo (domains/franka-hri-aria.pddl): its regret strategy against a human
  // who always passes (answer 1; lines left when the task is done are not read).
  const std::string sc = src("examples/aria-lab/demo.json");
  write(dir / "s.txt", join_lines(std::vector<std::string>(200, "1")));
  const Result r = run(
      {"play", sc, "--script", (dir / "s.txt").string(), "--record", (dir / "play.json").string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  ASSERT_EQ(run({"view", (dir / "play.json").string(), "-o", (dir / "play.html").string()}).code,
            0);
  const auto play = nlohmann::json::parse(read(dir / "play.json"));
  const fs::path shot = dir / "play.png", dom = dir / "dom.html", log = dir / "chromium.log";
  const std::string cmd = chromium +
                          " --headless --no-sandbox --disable-gpu --no-first-run"
                          " --user-data-dir=" +
                          quote((dir / "profile").string()) +
                          " --enable-logging=stderr --v=0 --window-size=1280,900"
                          " --screenshot=" +
                          quote(shot.string()) + " --dump-dom " +
                          quote("file://" + (dir / "play.html").string() + "#step=last") + " >" +
                          quote(dom.string()) + " 2>" + quote(log.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(log);
  const std::string d = read(dom), l = read(log);
  // No console output at all: the page logs nothing when it works.
  EXPECT_EQ(l.find("CONSOLE"), std::string::npos) << l;
  EXPECT_NE(d.find("<pre id=\"errors\"></pre>"), std::string::npos) << "page errors";
  // A real PNG screenshot.
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 10000u);
  EXPECT_EQ(read(shot).substr(1, 3), "PNG");
  // Step count, total cost, and the step shown (the last) from the DOM.
  const auto text_of = [&](const std::string& id) {
    std::smatch m;
    const std::regex re("id=\"" + id + "\"[^>]*>([^<]*)<");
    return std::regex_search(d, m, re) ? m[1].str() : std::string("?");
  };
  EXPECT_EQ(text_of("step-count"), std::to_string(play["steps"].size()));
  EXPECT_EQ(text_of("total-cost"), play["total_cost"].dump());
  EXPECT_EQ(text_of("cur-step"), std::to_string(play["steps"].size()));
  EXPECT_EQ(text_of("cost-so-far"), play["total_cost"].dump());
  EXPECT_EQ(text_of("finished"), "yes");
  ASSERT_TRUE(play["regret"].get<bool>());
  EXPECT_EQ(text_of("play-regret"), play["play_regret"].dump());
  EXPECT_EQ(text_of("u"), play["total_cost"].dump());
  // Every box drawn where the play file puts it at the last step.
  const auto& boxes = play["steps"].back()["after"]["boxes"];
  ASSERT_EQ(boxes.size(), 5u);
  std::size_t drawn = 0;
  const std::regex box_re("class=\"box\" data-box=\"([^\"]+)\" data-loc=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), box_re); it != std::sregex_iterator();
       ++it) {
    ++drawn;
    EXPECT_EQ(boxes.value((*it)[1].str(), std::string()), (*it)[2].str()) << (*it)[1];
  }
  EXPECT_EQ(drawn, boxes.size());
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(AriaDemo, GameSizeEqualsTheReferenceDemoBranch) {
  // A golden quasar produced itself (REFERENCE-SEMANTICS.md §9.12 describes the demo
  // branch's rules but states no size): 90,369 states and 496,507 edges, by the explicit
  // explorer. Re-derived by the symbolic engine's reachability in Goldens.AriaDemoGameAndProduct
  // (tests/io/goldens_test.cpp), which also explains the 90,242 the symbolic engine reports:
  // that is the reachable product (it stops where the task is done), not the game.
  const Result r = run({"game", src("examples/aria-lab/demo.json"), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["states"], 90369);
  EXPECT_EQ(j["edges"], 496507);
  // The scenario's name-before facts are exactly the string order of the human-region
  // location names (the demo compared names as strings).
  const auto sc = nlohmann::json::parse(read(src("examples/aria-lab/demo.json")));
  // The problem's human-region locations (uncommented "lK - hbox_loc" lines).
  const std::string problem = read(src("examples/aria-lab/problem.pddl"));
  std::vector<std::string> human;
  const std::regex hre("(^|\\n)[ \\t]*(l[0-9]+) - hbox_loc");
  for (auto it = std::sregex_iterator(problem.begin(), problem.end(), hre);
       it != std::sregex_iterator(); ++it)
    human.push_back((*it)[2].str());
  EXPECT_EQ(human.size(), 3u);
  std::set<std::string> want;
  for (const auto& a : human)
    for (const auto& b : human)
      if (a < b) want.insert("name-before(" + a + "," + b + ")");
  std::set<std::string> have;
  for (const auto& f : sc["facts"]) have.insert(f.get<std::string>());
  EXPECT_EQ(have, want);
}

}  // namespace
