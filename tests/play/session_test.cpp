// The play loop driven by scripts (a PlayIo that answers from a list of lines or as a
// policy), on the reference's §8.1 game tests and §8.2 regret-test problems; the play
// record (JSON) and the replay page built from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <functional>

#include "common/error.hpp"
#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "play/play.hpp"

namespace {

using quasar::play::HumanOption;
using quasar::play::Play;
using quasar::play::PlayCommand;
using quasar::play::PlayIo;
using quasar::play::RobotOption;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

std::unique_ptr<quasar::io::RunResult> solve(const std::string& file) {
  quasar::io::RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(quasar::io::load_scenario(example(file)), ro);
}

/// Answers from a script; when the script is used up, answers with `fallback` (which sees
/// the responses and returns a line), or ends the input.
class ScriptIo : public PlayIo {
 public:
  std::deque<std::string> script;
  std::function<std::string(std::span<const HumanOption>)> fallback;
  std::vector<Notice> notices;
  std::size_t robot_turns = 0, human_turns = 0, shown_all = 0;
  std::vector<HumanOption> last_responses;
  std::vector<RobotOption> last_options;

  void robot_turn(const Play&, std::span<const RobotOption> options, bool choosing, std::size_t,
                  bool all) override {
    ++robot_turns;
    at_robot_ = choosing;
    if (all) ++shown_all;
    last_options.assign(options.begin(), options.end());
  }
  void human_turn(const Play&, std::uint32_t, std::span<const HumanOption> r) override {
    ++human_turns;
    at_robot_ = false;
    last_responses.assign(r.begin(), r.end());
  }
  void notice(Notice kind, std::string_view) override { notices.push_back(kind); }
  std::optional<std::string> read_line() override {
    if (!script.empty()) {
      std::string s = script.front();
      script.pop_front();
      return s;
    }
    if (at_robot_) return std::string();  // the robot's default choice
    if (fallback) return fallback(last_responses);
    return std::nullopt;
  }
  std::size_t count(Notice k) const {
    return std::size_t(std::count(notices.begin(), notices.end(), k));
  }

 private:
  bool at_robot_ = false;
};

/// "The person" answers with the response of highest value (an adversarial human).
std::string worst(std::span<const HumanOption> r) {
  std::size_t pick = 0;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (r[i].value > r[pick].value) pick = i;
  return std::to_string(pick + 1);
}
std::string best(std::span<const HumanOption> r) {
  std::size_t pick = 0;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (r[i].value < r[pick].value) pick = i;
  return std::to_string(pick + 1);
}

TEST(PlayCommand, NumbersAreOneBasedAndExactlyInRange) {
  using K = PlayCommand::Kind;
  EXPECT_EQ(quasar::play::parse_command("1", 3).kind, K::pick);
  EXPECT_EQ(quasar::play::parse_command("1", 3).index, 0u);
  EXPECT_EQ(quasar::play::parse_command(" 3 ", 3).index, 2u);
  // The reference accepted n+1 (§7): here 0 and n+1 are bad input.
  EXPECT_EQ(quasar::play::parse_command("4", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("0", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("-1", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("2x", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("99999999999999999999999", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("", 3).kind, K::invalid);
  EXPECT_EQ(quasar::play::parse_command("", 3, 1).index, 1u);
  EXPECT_EQ(quasar::play::parse_command("u", 3).kind, K::undo);
  EXPECT_EQ(quasar::play::parse_command("q", 3).kind, K::quit);
  EXPECT_EQ(quasar::play::parse_command("?", 3).kind, K::help);
  EXPECT_EQ(quasar::play::parse_command("a", 3).kind, K::show_all);
  EXPECT_EQ(quasar::play::parse_command("p", 3).index, 0u);
  EXPECT_EQ(quasar::play::parse_command("1", 0).kind, K::invalid);
}

TEST(Play, AdversarialPersonPaysTheMinBudget) {
  // §8.1 test_adversarial_game 2: F(p01 & XF(p17)), min budget 9.
  auto r = solve("tests/games/minmax-2.json");
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  ScriptIo io;
  io.fallback = worst;
  const Play p = quasar::play::play_interactive(*model, io);
  ASSERT_TRUE(p.finished) << p.end;
  EXPECT_EQ(p.total_cost(), 9);
  EXPECT_EQ(p.initial_value, 9);
  EXPECT_EQ(io.robot_turns, p.steps.size());
  EXPECT_EQ(io.human_turns, p.steps.size());
  // Values fall by the step's cost along an adversarial play of an optimal strategy.
  for (const auto& s : p.steps) {
    EXPECT_EQ(s.value_before, s.robot_value);
    EXPECT_EQ(s.value_after, s.value_before - s.cost);
    EXPECT_EQ(s.robot_op, s.optimal.front());  // the deterministic tie-break
  }
  // autoplay with the adversarial policy is the same play.
  const Play a = quasar::play::autoplay(*model, quasar::play::HumanPolicy::adversarial);
  ASSERT_EQ(a.steps.size(), p.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    EXPECT_EQ(a.steps[i].human_op, p.steps[i].human_op);
}

TEST(Play, BadInputAsksAgainAndUndoTakesBackOneStep) {
  auto r = solve("tests/games/minmax-2.json");
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  ScriptIo io;
  // First human turn: bad inputs (0, n+1 where the pass + moves are listed, text), help,
  // "show all", then pass; second turn: pass, then undo twice (back to the first step's
  // human turn, then to before it), then an undo too many.
  io.script = {"0", "x", "?", "a", "p", "1", "u", "u", "u"};
  io.fallback = worst;
  const Play p = quasar::play::play_interactive(*model, io);
  ASSERT_TRUE(p.finished) << p.end;
  EXPECT_EQ(p.total_cost(), 9);
  EXPECT_EQ(io.count(PlayIo::Notice::bad_input), 2u);
  EXPECT_EQ(io.count(PlayIo::Notice::help), 1u);
  EXPECT_EQ(io.count(PlayIo::Notice::undone), 2u);
  EXPECT_EQ(io.count(PlayIo::Notice::nothing_to_undo), 1u);
  EXPECT_EQ(io.shown_all, 1u);
  // The first human turn offers the pass plus the moves; one more than that is bad input.
  auto r2 = solve("tests/games/minmax-2.json");
  auto model2 = quasar::synth::solution_strategy(*r2->game, r2->dfa_view, *r2->solution);
  ScriptIo probe;
  probe.script = {"q"};
  const Play q = quasar::play::play_interactive(*model2, probe);
  EXPECT_EQ(q.end, "quit");
  EXPECT_TRUE(q.steps.empty());
  const std::size_t n = probe.last_responses.size();
  ASSERT_GE(n, 1u);
  EXPECT_EQ(probe.last_responses.front().human_op, quasar::game::kNoMove);  // pass first
  ScriptIo off;
  off.script = {std::to_string(n + 1), std::to_string(n), "q"};
  const Play o = quasar::play::play_interactive(*model2, off);
  EXPECT_EQ(off.count(PlayIo::Notice::bad_input), 1u);
  EXPECT_EQ(o.steps.size(), 1u);
}

TEST(Play, EndOfInputQuits) {
  auto r = solve("tests/games/minmax-4.json");
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  ScriptIo io;
  io.script = {"1"};
  const Play p = quasar::play::play_interactive(*model, io);
  EXPECT_FALSE(p.finished);
  EXPECT_EQ(p.end, "quit (end of input)");
  EXPECT_EQ(p.steps.size(), 1u);
}

TEST(Play, CooperativePersonRealisesTheCooperativeValue) {
  auto r = solve("tests/games/coop-3.json");  // cooperative value 10
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  EXPECT_EQ(model->objective(), quasar::synth::Objective::coop);
  ScriptIo io;
  io.fallback = best;
  const Play p = quasar::play::play_interactive(*model, io);
  ASSERT_TRUE(p.finished) << p.end;
  EXPECT_EQ(p.total_cost(), 10);
}

TEST(Play, ChooseRobotListsEveryActionAndUndoReturnsToTheRobot) {
  auto r = solve("tests/games/minmax-4.json");  // F(p01 | p11), min budget 4
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  ScriptIo io;
  quasar::play::PlayOptions po;
  po.choose_robot = true;
  // Robot: the default (empty line); human: undo (back to the robot); robot: default again;
  // then an adversarial person and the default robot choice.
  io.script = {"", "u", ""};
  io.fallback = worst;
  const Play p = quasar::play::play_interactive(*model, io, po);
  ASSERT_TRUE(p.finished) << p.end;
  EXPECT_EQ(p.total_cost(), 4);
  EXPECT_EQ(io.count(PlayIo::Notice::undone), 1u);
  // At the initial state every enabled robot action is listed with its value; the optimal
  // ones have the min budget as value, the others more.
  const auto opts = quasar::play::robot_options(*model, model->initial());
  ASSERT_GT(opts.size(), 1u);
  for (const auto& o : opts) {
    if (o.optimal)
      EXPECT_EQ(o.value, 4);
    else
      EXPECT_GT(o.value, 4);
  }
}

TEST(Play, RegretTestProblemsMinBudget) {
  // §8.2 problems, min-max on the weighted game (f = 2: 8; f = 3: 12; problem_1 F(p00): 1).
  for (auto [file, v] : {std::pair{"tests/regret/min-budget-f2.json", 8},
                         std::pair{"tests/regret/min-budget-f3.json", 12},
                         std::pair{"tests/regret/issue3-p00.json", 1}}) {
    auto r = solve(file);
    auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
    ScriptIo io;
    io.fallback = worst;
    const Play p = quasar::play::play_interactive(*model, io);
    ASSERT_TRUE(p.finished) << file << ": " << p.end;
    EXPECT_EQ(p.total_cost(), v) << file;
    // A pass-always human never makes the robot pay more.
    const Play pass = quasar::play::autoplay(*model, quasar::play::HumanPolicy::pass);
    EXPECT_LE(pass.total_cost(), v) << file;
    EXPECT_FALSE(p.play_regret());  // not a regret model
  }
}

TEST(PlayRecord, JsonRoundTripAndPage) {
  auto r = solve("tests/games/minmax-2.json");
  auto model = quasar::synth::solution_strategy(*r->game, r->dfa_view, *r->solution);
  const Play p = quasar::play::autoplay(*model, quasar::play::HumanPolicy::adversarial);
  quasar::io::PlayMeta meta{"t", r->scenario.task, {{"b0", "A"}}};
  const auto j = quasar::io::play_json(r->arena, *r->game, p, meta);
  EXPECT_EQ(j["total_cost"], 9);
  EXPECT_EQ(j["steps"].size(), p.steps.size());
  EXPECT_EQ(j["world"]["kind"], "manipulation");
  EXPECT_EQ(j["initial"]["boxes"]["b1"], "l7");
  EXPECT_EQ(j["initial"]["robot"]["at"], "l0");
  // The task F(p01 & XF(p17)) ends with b1 on l7 and b0 on l1 (one step apart at the end).
  EXPECT_EQ(j["steps"].back()["after"]["boxes"]["b1"], "l7");
  EXPECT_TRUE(j["steps"].back()["after"]["accepting"].get<bool>());
  bool labelled = false;
  for (const auto& b : j["world"]["boxes"])
    labelled = labelled || (b["name"] == "b0" && b["label"] == "A");
  EXPECT_TRUE(labelled);
  const auto back = quasar::io::parse_play_json(j.dump(), "mem");
  EXPECT_EQ(back, j);
  const std::string html = quasar::io::play_html(j);
  EXPECT_NE(html.find("<svg id=\"scene\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // no fetches
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // The data element holds exactly the play: its text up to the first "</script>" is the
  // JSON of j (a "</script>" inside a name would end it early and not parse).
  const std::size_t open = html.find('>', html.find("id=\"play-data\"")) + 1;
  const std::size_t close = html.find("</script>", open);
  ASSERT_NE(close, std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(html.substr(open, close - open)), j);
  // Bad files name the problem.
  EXPECT_THROW(quasar::io::parse_play_json("{\"steps\": [}", "bad.json"), quasar::Error);
  try {
    quasar::io::parse_play_json(
        "{\"format\": \"quasar-play\", \"version\": 1, \"objective\": \"minmax\", "
        "\"total_cost\": 0}",
        "bad.json");
    FAIL();
  } catch (const quasar::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing \"world\""), std::string::npos) << e.what();
  }
}

TEST(PlayRecord, ScriptInsideANameCannotEndTheDataElement) {
  nlohmann::json j = {{"format", "quasar-play"},
                      {"scenario", "x</script><b>"},
                      {"world", {{"kind", "generic"}}},
                      {"initial", {{"atoms", {"</script>"}}}},
                      {"steps", nlohmann::json::array()},
                      {"total_cost", 0},
                      {"objective", "minmax"}};
  const std::string html = quasar::io::play_html(j);
  const std::string open = "id=\"play-data\">";
  const auto data = html.find(open);
  ASSERT_NE(data, std::string::npos);
  const auto end = html.find("</script>", data);
  const std::string body = html.substr(data + open.size(), end - data - open.size());
  EXPECT_EQ(nlohmann::json::parse(body)["initial"]["atoms"][0], "</script>");
}

}  // namespace

namespace {

std::unique_ptr<quasar::io::RunResult> solve_regret(const std::string& file) {
  auto sc = quasar::io::load_scenario(example(file));
  sc.objective = quasar::synth::Objective::regret;
  quasar::io::RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(sc, ro);
}

TEST(RegretPlay, AdversarialPersonMeetsTheRegretValue) {
  // §8.2: regret 7 (f = 2), 11 (f = 3, two chances), 1 (issue 3, problem_1).
  for (auto [file, regret] : {std::pair{"tests/regret/min-budget-f2.json", 7},
                              std::pair{"tests/regret/min-budget-f3.json", 11},
                              std::pair{"tests/regret/issue3.json", 1}}) {
    auto r = solve_regret(file);
    ASSERT_TRUE(r->regret) << file;
    auto model = quasar::io::run_strategy(*r);
    EXPECT_EQ(model->memory_names(), (std::vector<std::string>{"u", "b"}));
    EXPECT_EQ(model->objective(), quasar::synth::Objective::regret);
    ScriptIo io;
    io.fallback = worst;  // the response of highest regret value
    const Play p = quasar::play::play_interactive(*model, io);
    ASSERT_TRUE(p.finished) << file << ": " << p.end;
    EXPECT_EQ(p.initial_value, regret) << file;
    ASSERT_TRUE(p.play_regret());
    EXPECT_EQ(*p.play_regret(), regret) << file;
    // u is the cost so far, b only decreases, the regret value never rises, within budget.
    for (const auto& s : p.steps) {
      EXPECT_EQ(s.after.memory.word[0], s.cost_so_far);
      EXPECT_LE(s.after.memory.word[1], s.before.memory.word[1]);
      EXPECT_LE(s.value_after, s.value_before);
      EXPECT_EQ(s.robot_value, s.value_before);
    }
    EXPECT_LE(p.total_cost(), r->regret->report().budget);
    // A cooperative human never leaves the robot with more regret.
    const Play coop = quasar::play::autoplay(*model, quasar::play::HumanPolicy::cooperative);
    ASSERT_TRUE(coop.finished);
    EXPECT_LE(*coop.play_regret(), regret);
    // The record carries u, b and the play's regret.
    const auto j = quasar::io::play_json(*r, p);
    EXPECT_TRUE(j["regret"].get<bool>());
    EXPECT_EQ(j["play_regret"], regret);
    EXPECT_EQ(j["steps"].back()["after"]["u"], p.total_cost());
  }
}

TEST(RegretPlay, OverBudgetActionsAreListedAsLosing) {
  auto r = solve_regret("tests/regret/issue3.json");  // min budget 4, B = 5
  auto model = quasar::io::run_strategy(*r);
  const auto b = r->regret->report().budget;
  ASSERT_EQ(b, 5);
  // Walk the adversarial play; wherever an action would pass B, its value is inf.
  const Play p = quasar::play::autoplay(*model, quasar::play::HumanPolicy::adversarial);
  bool saw = false;
  for (const auto& s : p.steps)
    for (const auto& o : quasar::play::robot_options(*model, s.before))
      if (s.before.memory.word[0] + o.cost > b) {
        saw = true;
        EXPECT_EQ(o.value, quasar::dd::kInf);
        EXPECT_FALSE(o.optimal);
      }
  EXPECT_TRUE(saw);
}

}  // namespace
