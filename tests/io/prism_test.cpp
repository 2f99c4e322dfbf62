// The PRISM-games export, checked by an independent evaluator of the model text
// (prism_eval.hpp): every state's value and every reward of the exported model against
// quasar's product, on adversarial action and scenario names, and on the golden
// tests/export/tiny.prism (which quasar wrote; re-derived here from the product).
#include "io/prism.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "game/explicit_game.hpp"
#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "prism_eval.hpp"
#include "synth/explicit.hpp"
#include "tests/common/scratch.hpp"

namespace {

using quasar::test::read_file;

namespace fs = std::filesystem;
namespace pe = quasar_test::prism;
using quasar::io::Scenario;

std::string write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return (dir / name).string();
}

// Names chosen to collide under "non-alphanumerics become '_'" plus an operator-number
// suffix: a-b (100) and a_b (1) are both "a_b", a_b_1 (50) is "a_b" + "_1"; a_b_1 is met
// before a_b. done and stuck are the export's own loop names; trap leads to a state where
// the robot has no action. Value of F(g): a_b_1 then a_b = 51 (a-b alone costs 100).
const std::string kNames = R"((define (domain names)
 (:requirements :strips :negative-preconditions :action-costs)
 (:predicates (p) (g) (t) (z) (w))
 (:functions (total-cost) - number)
 (:action a-b :parameters () :precondition (and (not (p)) (not (t)))
  :effect (and (g) (increase (total-cost) 100)))
 (:action a_b :parameters () :precondition (and (p) (not (t)))
  :effect (and (g) (increase (total-cost) 1)))
 (:action a_b_1 :parameters () :precondition (and (not (p)) (not (t)))
  :effect (and (p) (increase (total-cost) 50)))
 (:action done :parameters () :precondition (and (not (z)) (not (t)))
  :effect (and (z) (increase (total-cost) 7)))
 (:action stuck :parameters () :precondition (and (not (p)) (not (t)))
  :effect (and (t) (increase (total-cost) 3)))
 (:action human-wave :parameters () :precondition (not (w)) :effect (w)))
)";

/// The exporter's documented numbering: non-accepting product states first, then the
/// accepting ones, each in product order (docs/formats.md).
std::vector<std::int64_t> prism_ids(const quasar::game::ProductGame& product) {
  std::vector<std::int64_t> id(product.graph.num_states());
  std::int64_t next = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t p = 0; p < id.size(); ++p)
      if (bool(product.accepting[p]) == (pass == 1)) id[p] = next++;
  return id;
}

/// Checks the model text against the product: structure, every reward, label injectivity,
/// and every product state's min-max value. Returns the initial value.
std::int64_t check_against_product(const std::string& text,
                                   const quasar::game::ProductGame& product) {
  const pe::Model m = pe::parse(text);
  const auto& g = product.graph;
  const auto id = prism_ids(product);
  const std::int64_t C = g.num_choices();
  EXPECT_EQ(m.c_max, C);
  EXPECT_EQ(m.c_init, C);
  EXPECT_EQ(m.s_init, id[g.initial]);
  EXPECT_EQ(m.goal_from, std::int64_t(g.num_states() - product.num_accepting()));
  // Every robot command is one product choice, with its label's reward = its cost; labels
  // and (robot operator, cost) pairs are in one-to-one correspondence.
  std::map<std::string, std::pair<std::uint32_t, std::int64_t>> robot_label;
  std::map<std::pair<std::uint32_t, std::int64_t>, std::string> label_of_robot;
  std::map<std::string, std::uint32_t> human_label;
  std::map<std::uint32_t, std::string> label_of_human;
  std::set<std::int64_t> choices_seen;
  std::vector<std::set<std::int64_t>> targets(std::size_t(C) + 1);
  for (const auto& cmd : m.commands) {
    SCOPED_TRACE(cmd.label);
    const auto reward = m.reward.count(cmd.label) ? m.reward.at(cmd.label) : 0;
    if (m.owner.at(cmd.label) == "robot" && cmd.update.count("c")) {
      const std::int64_t k = cmd.update.at("c");
      EXPECT_TRUE(choices_seen.insert(k).second) << "choice " << k << " twice";
      EXPECT_EQ(reward, g.choice_cost.at(std::size_t(k)));
      const auto key = std::make_pair(g.choice_op.at(std::size_t(k)), g.choice_cost[k]);
      EXPECT_EQ(robot_label.emplace(cmd.label, key).first->second, key) << "label collision";
      EXPECT_EQ(label_of_robot.emplace(key, cmd.label).first->second, cmd.label);
      EXPECT_EQ(cmd.guard.size(), 2u);
      // The choice's own product state.
      std::int64_t from = -1;
      for (std::uint32_t p = 0; p < g.num_states(); ++p)
        if (std::uint32_t(k) >= g.choice_begin[p] && std::uint32_t(k) < g.choice_begin[p + 1])
          from = id[p];
      EXPECT_EQ(cmd.guard[1].n, from);
    } else if (m.owner.at(cmd.label) == "robot") {
      EXPECT_EQ(reward, 0) << "a loop (r_done / r_stuck) is charged";
      EXPECT_TRUE(cmd.update.empty());
    } else {
      EXPECT_EQ(m.owner.at(cmd.label), "human");
      if (cmd.guard.size() != 1u) throw std::runtime_error("human guard: " + cmd.label);
      const std::int64_t k = cmd.guard[0].n;
      const std::int64_t t = cmd.update.at("s");
      targets.at(std::size_t(k)).insert(t);
      // The human operators that lead there; when only one does, the label is its own.
      std::set<std::uint32_t> ops;
      for (std::uint32_t r = g.resp_begin[k]; r < g.resp_begin[k + 1]; ++r)
        if (id[g.resp_target[r]] == t) ops.insert(g.resp_op[r]);
      EXPECT_FALSE(ops.empty());
      if (ops.size() == 1) {
        const std::uint32_t op = *ops.begin();
        EXPECT_EQ(cmd.label == "h_pass", op == quasar::game::kNoMove) << cmd.label;
        EXPECT_EQ(human_label.emplace(cmd.label, op).first->second, op) << "label collision";
        EXPECT_EQ(label_of_human.emplace(op, cmd.label).first->second, cmd.label);
      }
    }
  }
  EXPECT_EQ(
      choices_seen.size(), std::size_t(C) - [&] {
        std::size_t skipped = 0;  // choices of accepting states are not exported
        for (std::uint32_t p = 0; p < g.num_states(); ++p)
          if (product.accepting[p]) skipped += g.choice_begin[p + 1] - g.choice_begin[p];
        return skipped;
      }());
  for (std::int64_t k = 0; k < C; ++k) {
    if (!choices_seen.count(k)) continue;
    std::set<std::int64_t> want;
    for (std::uint32_t r = g.resp_begin[k]; r < g.resp_begin[k + 1]; ++r)
      want.insert(id[g.resp_target[r]]);
    EXPECT_EQ(targets[std::size_t(k)], want) << "responses of choice " << k;
  }
  // Every state's value.
  const pe::Solved solved = pe::solve(m);
  const auto values = quasar::synth::solve_product(product, quasar::synth::Objective::minmax);
  for (std::uint32_t p = 0; p < g.num_states(); ++p) {
    const std::int64_t want = values.value[p] == quasar::dd::kInf ? pe::kInf : values.value[p];
    EXPECT_EQ(solved.value.at(std::size_t(id[p])).at(std::size_t(C)), want)
        << "product state " << p;
  }
  return solved.value.at(std::size_t(m.s_init)).at(std::size_t(C));
}

TEST(PrismExport, AdversarialNamesEveryStateAndReward) {
  const fs::path dir = fs::temp_directory_path() / ("quasar_prism_" + std::to_string(::getpid()));
  Scenario sc;
  sc.domain = write(dir, "domain.pddl", kNames);
  sc.problem = write(dir, "problem.pddl", "(define (problem p) (:domain names) (:init))");
  sc.task = "F(g)";
  // A '\r' ends a PRISM comment: the rest would be read as model text.
  sc.name = "evil\rconst int x = 1;\nsecond\x01line";
  sc.engine = quasar::synth::Engine::explicit_state;
  quasar::io::RunOptions ro;
  ro.need_explicit_game = true;
  auto r = quasar::io::run_pipeline(sc, ro);
  ASSERT_EQ(r->solution->initial_value(), 51);
  const auto product = quasar::game::build_product(*r->game, r->dfa_view);
  const std::string text = quasar::io::prism_model(*r);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("// scenario: evil\\x0dconst int x = 1;"), std::string::npos) << text;
  EXPECT_NE(text.find("// second\\x01line"), std::string::npos) << text;
  EXPECT_EQ(check_against_product(text, product), 51) << text;
  // The export's loop labels stay the export's own.
  EXPECT_NE(text.find("[r_done] c="), std::string::npos);
  EXPECT_NE(text.find("[r_stuck] c="), std::string::npos);
  fs::remove_all(dir);
}

TEST(PrismExport, LabelsAreInjectiveOnAdversarialNames) {
  const std::vector<std::string> names = {
      "a-b", "a_b", "a_b_1", "a__b", "_a_b", "a_b_", "done", "stuck", "pass", "r_done", "",
      "_",   "-",   "1",     "x_1",  "x",    "é",    "\xff", "a b",   "a\rb", "a_b_1x1"};
  std::set<std::string> seen;
  std::uint32_t key = 0;
  for (char player : {'r', 'h'})
    for (const auto& n : names)
      for (const std::string suffix : {"", "x1", "x2"}) {
        const std::string l = quasar::io::prism_label(player, n, std::to_string(key++) + suffix);
        EXPECT_TRUE(std::regex_match(l, std::regex("[A-Za-z_][A-Za-z0-9_]*"))) << l;
        EXPECT_TRUE(seen.insert(l).second) << "collision: " << l;
        EXPECT_NE(l, "r_done");
        EXPECT_NE(l, "r_stuck");
        EXPECT_NE(l, "h_pass");
      }
  EXPECT_EQ(quasar::io::prism_label('r', "transit(b0,l0,l6)", "12"), "r_transit_b0_l0_l6_12");
}

// tests/export/tiny.prism is a golden file that quasar itself wrote (see
// tests/export/README.md): re-derived here from the product by the independent evaluator,
// and the exporter must still write it byte for byte.
TEST(PrismExport, GoldenTinyModelRederived) {
  const std::string dir = std::string(QUASAR_SOURCE_DIR) + "/tests/export/";
  Scenario sc = quasar::io::load_scenario(dir + "tiny.json");
  sc.engine = quasar::synth::Engine::explicit_state;
  quasar::io::RunOptions ro;
  ro.need_explicit_game = true;
  auto r = quasar::io::run_pipeline(sc, ro);
  const auto product = quasar::game::build_product(*r->game, r->dfa_view);
  const std::string golden = read_file(dir + "tiny.prism");
  EXPECT_EQ(check_against_product(golden, product), 7);
  EXPECT_EQ(quasar::io::prism_model(*r), golden);
}

}  // namespace
