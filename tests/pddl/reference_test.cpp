// The reference's PDDL inputs (../shared/reference/pddl): every pair parses and translates;
// ground operator counts follow REFERENCE-SEMANTICS.md §1.2 with reachability pruning off
// (pyperplan's grounding) and the relaxed-reachability formulas with it on; invariant
// synthesis yields one robot-configuration variable and one variable per box.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "pddl/pddl.hpp"

namespace {

using quasar::pddl::Task;
using quasar::pddl::TranslateOptions;
namespace fs = std::filesystem;

const std::string kRef = std::string(QUASAR_SHARED_DIR) + "/reference/pddl/";

struct Shape {
  std::vector<std::string> boxes, locs, hlocs;  // O, L, H
};

bool has_type(const quasar::pddl::Object& o, const std::string& t) {
  return std::find(o.types.begin(), o.types.end(), t) != o.types.end();
}

Shape shape(const Task& t) {
  Shape s;
  for (const auto& o : t.objects) {
    if (has_type(o, "box")) s.boxes.push_back(o.name);
    if (has_type(o, "box_loc")) s.locs.push_back(o.name);
    if (has_type(o, "hbox_loc")) s.hlocs.push_back(o.name);
  }
  return s;
}

std::map<std::string, long> op_counts(const Task& t) {
  std::map<std::string, long> m;
  for (const auto& op : t.operators) ++m[op.name];
  return m;
}

int var_index(const Task& t, const std::string& name) {
  for (std::size_t v = 0; v < t.variables.size(); ++v)
    if (t.variables[v].name == name) return static_cast<int>(v);
  return -1;
}

std::string initial_value(const Task& t, const std::string& var) {
  int v = var_index(t, var);
  if (v < 0) return "<no variable " + var + ">";
  return t.variables[v].values[t.initial[v]];
}

/// Every (domain, problem) pair of the reference folder.
std::vector<std::pair<std::string, std::string>> reference_pairs() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(kRef)) {
    if (!e.is_regular_file() || e.path().extension() != ".pddl") continue;
    if (e.path().filename() == "domain.pddl") continue;
    fs::path dir = e.path().parent_path();
    fs::path dom = dir / "domain.pddl";
    if (!fs::exists(dom)) dom = dir.parent_path() / "domain.pddl";  // iros23/varying_*/pXX
    out.emplace_back(dom.string(), e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

const std::string kRobot = "holding(*)|ready(*)|to-obj(*)";

TEST(PddlReference, FindsAllReferenceProblems) {
  // 8 tests/ + 3 franka_regret_world + 1 aria_lab + 16 iros23 problem files.
  EXPECT_GE(reference_pairs().size(), 28u);
}

TEST(PddlReference, Problem1OfRegretTestsMatchesSection12) {
  TranslateOptions o;
  o.reachability_pruning = false;
  Task t = quasar::pddl::translate(kRef + "tests/test_regret_synthesis/domain.pddl",
                                   kRef + "tests/test_regret_synthesis/problem_1.pddl", o);
  auto c = op_counts(t);
  EXPECT_EQ(c["transit"], 50);
  EXPECT_EQ(c["grasp"], 10);
  EXPECT_EQ(c["transfer"], 32);
  EXPECT_EQ(c["release"], 8);
  EXPECT_EQ(c["human-move"], 4);
  EXPECT_EQ(t.operators.size(), 104u);
  EXPECT_EQ(t.atoms.size(), 24u);  // "24 facts (verified)"
  ASSERT_EQ(t.variables.size(), 3u);
  EXPECT_EQ(t.variables[0].name, kRobot);
  EXPECT_EQ(t.variables[0].values.size(), 12u);
  EXPECT_EQ(t.variables[1].name, "on(b0,*)");
  EXPECT_EQ(t.variables[2].name, "on(b1,*)");
  EXPECT_EQ(t.variables[1].values.size(), 6u);
  EXPECT_EQ(initial_value(t, kRobot), "ready(else)");
  EXPECT_EQ(initial_value(t, "on(b0,*)"), "on(b0,l0)");
  EXPECT_EQ(initial_value(t, "on(b1,*)"), "on(b1,l6)");
  EXPECT_EQ(t.domain_name, "dynamic_regret_franka_box_world");
  EXPECT_EQ(t.problem_name, "dynamic_regret_franka_world");
}

TEST(PddlReference, OperatorsOfTheIrosDomainAreTheReferenceOnes) {
  TranslateOptions o;
  o.reachability_pruning = false;
  Task t = quasar::pddl::translate(kRef + "tests/test_regret_synthesis/domain.pddl",
                                   kRef + "tests/test_regret_synthesis/problem_1.pddl", o);
  auto find = [&](const std::string& s) -> const quasar::pddl::Operator* {
    for (const auto& op : t.operators)
      if (op.str() == s) return &op;
    return nullptr;
  };
  int robot = var_index(t, kRobot), b0 = var_index(t, "on(b0,*)");
  auto value = [&](int var, const std::string& atom) {
    const auto& vals = t.variables[var].values;
    return static_cast<std::uint32_t>(std::find(vals.begin(), vals.end(), atom) - vals.begin());
  };
  // No-ops are gone (transfer b l l, human-move b l l); transit b l l stays (it changes state).
  EXPECT_EQ(find("transfer(b0,l1,l1)"), nullptr);
  EXPECT_EQ(find("human-move(b1,l6,l6)"), nullptr);
  ASSERT_NE(find("transit(b0,l0,l0)"), nullptr);
  const auto* g = find("grasp(b0,l1)");
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->precondition.size(), 2u);
  EXPECT_EQ(g->precondition[0].var, static_cast<std::uint32_t>(robot));
  EXPECT_EQ(g->precondition[0].value, value(robot, "to-obj(b0)"));
  EXPECT_EQ(g->precondition[1].var, static_cast<std::uint32_t>(b0));
  EXPECT_EQ(g->precondition[1].value, value(b0, "on(b0,l1)"));
  ASSERT_EQ(g->effects.size(), 2u);  // deletes are implied by the adds in the same group
  EXPECT_EQ(g->effects[0].var, static_cast<std::uint32_t>(robot));
  EXPECT_EQ(g->effects[0].value, value(robot, "holding(l1)"));
  EXPECT_EQ(g->effects[1].var, static_cast<std::uint32_t>(b0));
  EXPECT_EQ(g->effects[1].value, value(b0, "on(b0,ee)"));
  EXPECT_TRUE(g->effects[0].condition.empty());
  EXPECT_EQ(g->cost, 1);
  const auto* tr = find("transfer(b0,else,l6)");
  ASSERT_NE(tr, nullptr);
  ASSERT_EQ(tr->effects.size(), 1u);  // (on b ee) is pre and add: dropped
  EXPECT_EQ(tr->effects[0].value, value(robot, "holding(l6)"));
  // Operator order: by action (domain order), then arguments in object order.
  std::vector<std::string> names;
  for (const auto& op : t.operators)
    if (names.empty() || names.back() != op.name) names.push_back(op.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"transit", "grasp", "transfer", "release", "human-move"}));
  EXPECT_EQ(t.operators[0].str(), "transit(b0,else,else)");
  EXPECT_EQ(t.operators[1].str(), "transit(b0,else,l0)");
}

class EveryReferenceProblem : public ::testing::TestWithParam<std::pair<std::string, std::string>> {
};

TEST_P(EveryReferenceProblem, CountsFollowTheFormulas) {
  const auto& [dom, prob] = GetParam();
  for (bool pruning : {false, true}) {
    SCOPED_TRACE(prob + (pruning ? " (pruning)" : " (no pruning)"));
    TranslateOptions o;
    o.reachability_pruning = pruning;
    Task t = quasar::pddl::translate(dom, prob, o);
    Shape s = shape(t);
    const long O = static_cast<long>(s.boxes.size()), L = static_cast<long>(s.locs.size()),
               H = static_cast<long>(s.hlocs.size());
    ASSERT_GT(O, 0);
    ASSERT_EQ(t.variables.size(), static_cast<std::size_t>(O + 1));
    EXPECT_EQ(t.variables[0].name, kRobot);
    for (long b = 0; b < O; ++b) EXPECT_EQ(t.variables[b + 1].name, "on(" + s.boxes[b] + ",*)");
    for (const auto& v : t.variables)
      for (auto a : v.atom) EXPECT_GE(a, 0) << v.name << " has a none value";
    // Which boxes start at `else`, and where the robot starts.
    std::vector<int> at_else(O, 0);
    for (long b = 0; b < O; ++b)
      at_else[b] = initial_value(t, "on(" + s.boxes[b] + ",*)") == "on(" + s.boxes[b] + ",else)";
    const std::string start = initial_value(t, kRobot);
    EXPECT_EQ(start.rfind("ready(", 0), 0u) << start;
    const long any_else = std::count(at_else.begin(), at_else.end(), 1) > 0 ? 1 : 0;
    auto c = op_counts(t);
    if (!pruning) {
      EXPECT_EQ(c["transit"], O * (L + 1) * (L + 1));
      EXPECT_EQ(c["grasp"], O * (L + 1));
      EXPECT_EQ(c["transfer"], O * (L + 1) * L - O * L);
      EXPECT_EQ(c["release"], O * L);
      EXPECT_EQ(c["human-move"], O * H * (H - 1));
      EXPECT_EQ(t.variables[0].values.size(), static_cast<std::size_t>(2 * L + 2 + O));
      for (long b = 0; b < O; ++b)
        EXPECT_EQ(t.variables[b + 1].values.size(), static_cast<std::size_t>(L + 2));
      EXPECT_EQ(t.atoms.size(), static_cast<std::size_t>(2 * (L + 1) + O + O * (L + 2)));
    } else {
      // Delete relaxation from the initial state: (on b else) is reachable only if b starts
      // there, (holding else) only if some box does, (ready else) only if the robot does.
      const long ready_else = start == "ready(else)" ? 1 : 0;
      long transit = 0, grasp = 0;
      for (long b = 0; b < O; ++b) {
        transit += (L + ready_else) * (L + at_else[b]);
        grasp += L + at_else[b];
      }
      EXPECT_EQ(c["transit"], transit);
      EXPECT_EQ(c["grasp"], grasp);
      EXPECT_EQ(c["transfer"], O * ((L + any_else) * L - L));
      EXPECT_EQ(c["release"], O * L);
      EXPECT_EQ(c["human-move"], O * H * (H - 1));
      EXPECT_EQ(t.variables[0].values.size(),
                static_cast<std::size_t>(L + ready_else + L + any_else + O));
      for (long b = 0; b < O; ++b)
        EXPECT_EQ(t.variables[b + 1].values.size(), static_cast<std::size_t>(L + 1 + at_else[b]));
    }
    // atom_var/atom_value are consistent with the variables.
    ASSERT_EQ(t.atom_var.size(), t.atoms.size());
    for (std::size_t a = 0; a < t.atoms.size(); ++a)
      EXPECT_EQ(t.variables[t.atom_var[a]].atom[t.atom_value[a]], static_cast<std::int32_t>(a));
  }
}

INSTANTIATE_TEST_SUITE_P(Pddl, EveryReferenceProblem, ::testing::ValuesIn(reference_pairs()),
                         [](const auto& test_info) {
                           std::string n = test_info.param.second.substr(kRef.size());
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(PddlReference, InitialStatesOfSelectedProblems) {
  Task p09 =
      quasar::pddl::translate(kRef + "iros23/domain.pddl", kRef + "iros23/varying_locs/p09.pddl");
  EXPECT_EQ(initial_value(p09, kRobot), "ready(else)");
  EXPECT_EQ(initial_value(p09, "on(b0,*)"), "on(b0,l0)");
  EXPECT_EQ(initial_value(p09, "on(b1,*)"), "on(b1,l6)");
  EXPECT_EQ(initial_value(p09, "on(b2,*)"), "on(b2,l1)");
  Task aria =
      quasar::pddl::translate(kRef + "aria_lab/domain.pddl", kRef + "aria_lab/problem.pddl");
  EXPECT_EQ(initial_value(aria, "on(b0,*)"), "on(b0,l3)");
  EXPECT_EQ(initial_value(aria, "on(b1,*)"), "on(b1,else)");
  EXPECT_EQ(initial_value(aria, "on(b2,*)"), "on(b2,else)");
  EXPECT_EQ(initial_value(aria, "on(b3,*)"), "on(b3,l8)");
  EXPECT_EQ(initial_value(aria, "on(b4,*)"), "on(b4,else)");
  auto c = op_counts(aria);  // pruned: 8*(7*5+3), 35+3, 5*(8*7-7), 35, 5*3*2
  EXPECT_EQ(c["transit"], 304);
  EXPECT_EQ(c["grasp"], 38);
  EXPECT_EQ(c["transfer"], 245);
  EXPECT_EQ(c["release"], 35);
  EXPECT_EQ(c["human-move"], 30);
  Task game = quasar::pddl::translate(kRef + "tests/test_quantitative_games/domain.pddl",
                                      kRef + "tests/test_quantitative_games/problem.pddl");
  EXPECT_EQ(initial_value(game, kRobot), "ready(l0)");
}

TEST(PddlReference, BooleanEncodingWithoutInvariants) {
  TranslateOptions o;
  o.invariant_synthesis = false;
  o.reachability_pruning = false;
  Task t = quasar::pddl::translate(kRef + "tests/test_regret_synthesis/domain.pddl",
                                   kRef + "tests/test_regret_synthesis/problem_1.pddl", o);
  EXPECT_EQ(t.variables.size(), 24u);
  EXPECT_EQ(t.operators.size(), 104u);
  for (const auto& v : t.variables) {
    ASSERT_EQ(v.values.size(), 2u);
    EXPECT_EQ(v.atom[0], -1);
  }
}

}  // namespace
