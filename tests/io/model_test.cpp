// No silent model changes: a robot that may only wait keeps its cost-only action, the
// human rule can live in the domain, and a world without human actions or with costly
// human actions says so. Values are checked on both engines (explicit and symbolic), and by
// the independent checker.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "game/load.hpp"
#include "io/pipeline.hpp"
#include "io/scenario.hpp"

namespace {

using quasar::Error;
using quasar::ErrorKind;
using quasar::io::Scenario;

// A door the human may open; the robot can press the switch only through the open door,
// and otherwise can only wait. Task F(lit): cooperatively, wait (1) then press (1) = 2.
const std::string kDoor = R"((define (domain door)
 (:requirements :strips :negative-preconditions :action-costs)
 (:predicates (open) (lit))
 (:functions (total-cost) - number)
 HUMAN
 (:action wait :parameters () :precondition () :effect (increase (total-cost) 1))
 (:action press :parameters () :precondition (and (open) (not (lit)))
  :effect (and (lit) (increase (total-cost) 1)))
 (:action OPENER :parameters () :precondition (not (open))
  :effect (and (open) COST)))
)";
const std::string kDoorProblem = "(define (problem p) (:domain door) (:init))";

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string door(const std::string& human, const std::string& opener, const std::string& cost) {
  std::string d = kDoor;
  d.replace(d.find("HUMAN"), 5, human);
  d.replace(d.find("OPENER"), 6, opener);
  d.replace(d.find("COST"), 4, cost);
  return d;
}

Scenario door_scenario(const std::string& domain_text, const std::string& tag) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("quasar_model_test_" + tag)).string();
  Scenario sc;
  sc.domain = write(dir, "domain.pddl", domain_text);
  sc.problem = write(dir, "problem.pddl", kDoorProblem);
  sc.task = "F(lit)";
  return sc;
}

TEST(Model, RobotMayWaitOnBothEngines) {
  for (auto engine : {quasar::synth::Engine::explicit_state, quasar::synth::Engine::symbolic}) {
    for (auto objective : {quasar::synth::Objective::coop, quasar::synth::Objective::minmax}) {
      SCOPED_TRACE(std::string(quasar::io::to_string(engine)) + " " +
                   quasar::io::to_string(objective));
      Scenario sc = door_scenario(door("", "human-open", ""), "wait");
      sc.engine = engine;
      sc.objective = objective;
      auto r = quasar::io::run_pipeline(sc);
      // wait is a robot operator with no effect, kept with its cost.
      std::vector<std::string> robot;
      for (auto op : r->arena.robot_ops)
        robot.push_back(r->arena.task.operators[op].str() + "=" +
                        std::to_string(r->arena.task.operators[op].cost));
      EXPECT_EQ(robot, (std::vector<std::string>{"wait()=1", "press()=1"}));
      if (objective == quasar::synth::Objective::coop) {
        EXPECT_EQ(r->solution->initial_value(), 2);  // wait, the human opens, press
      } else {
        EXPECT_EQ(r->solution->initial_value(), quasar::dd::kInf);  // the human never opens
      }
      ASSERT_TRUE(r->check.has_value());
      EXPECT_TRUE(r->check->ok) << r->check->message;
    }
  }
}

TEST(Model, OwnersAndWarnings) {
  {  // the default rule: by prefix; a cost on the human's action is reported
    Scenario sc = door_scenario(door("", "human-open", "(increase (total-cost) 5)"), "prefix");
    auto a = quasar::game::load_arena(sc.domain, sc.problem);
    ASSERT_EQ(a.owners.size(), 3u);
    EXPECT_EQ(a.owners[0].action, "wait");
    EXPECT_FALSE(a.owners[0].human);
    EXPECT_EQ(a.owners[0].reason, "matches no human rule");
    EXPECT_EQ(a.owners[2].action, "human-open");
    EXPECT_TRUE(a.owners[2].human);
    EXPECT_EQ(a.owners[2].reason, "name starts with 'human'");
    EXPECT_EQ(a.owners[2].operators, 1u);
    ASSERT_EQ(a.task.warnings.size(), 1u);
    EXPECT_NE(a.task.warnings[0].find("human action 'human-open' has a cost (e.g. 5)"),
              std::string::npos)
        << a.task.warnings[0];
  }
  {  // nothing matches the rule: the world has no human operator, and says so
    Scenario sc = door_scenario(door("", "door-opens", ""), "nohuman");
    auto a = quasar::game::load_arena(sc.domain, sc.problem);
    EXPECT_TRUE(a.human_ops.empty());
    ASSERT_EQ(a.task.warnings.size(), 1u);
    EXPECT_NE(a.task.warnings[0].find("no action is the human's (human rule: prefix 'human')"),
              std::string::npos)
        << a.task.warnings[0];
  }
  {  // the domain states it: (:human-actions door-opens)
    Scenario sc = door_scenario(door("(:human-actions door-opens)", "door-opens", ""), "decl");
    auto a = quasar::game::load_arena(sc.domain, sc.problem);
    ASSERT_EQ(a.human_ops.size(), 1u);
    EXPECT_EQ(a.task.operators[a.human_ops[0]].name, "door-opens");
    EXPECT_EQ(a.owners[2].reason, "declared in the domain's (:human-actions ...)");
    EXPECT_EQ(a.owners[0].reason, "not in the domain's (:human-actions ...)");
    EXPECT_TRUE(a.task.warnings.empty());
    sc.objective = quasar::synth::Objective::coop;
    EXPECT_EQ(quasar::io::run_pipeline(sc)->solution->initial_value(), 2);
    // A rule of the user's on top of the domain's declaration is an error, not a merge.
    quasar::game::LoadOptions lo;
    lo.arena.human.names = {"wait"};
    try {
      quasar::game::load_arena(sc.domain, sc.problem, lo);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::usage);
      EXPECT_NE(e.message().find("declares its human actions"), std::string::npos) << e.what();
    }
  }
}

// A user's human rule whose prefix or name matches no action is an error naming it: it
// used to give every action to the robot in silence (issue 20).
TEST(Model, HumanRuleThatMatchesNothing) {
  Scenario sc = door_scenario(door("", "human-open", ""), "nomatch");
  for (const bool by_name : {true, false}) {
    quasar::game::LoadOptions lo;
    if (by_name) {
      lo.arena.human.prefixes.clear();
      lo.arena.human.names = {"human-open", "nonexistent"};
    } else {
      lo.arena.human.prefixes = {"human", "zzz"};
    }
    try {
      quasar::game::load_arena(sc.domain, sc.problem, lo);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::usage);
      const std::string want = by_name ? "the human action 'nonexistent' (--human-action"
                                       : "the human prefix 'zzz' (--human-prefix";
      EXPECT_NE(e.message().find(want), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("(actions: wait, "), std::string::npos) << e.what();
    }
  }
  // Every part of the rule matches: no error, and the owners are as named.
  quasar::game::LoadOptions lo;
  lo.arena.human.prefixes.clear();
  lo.arena.human.names = {"HUMAN-OPEN"};
  const auto a = quasar::game::load_arena(sc.domain, sc.problem, lo);
  EXPECT_EQ(a.human_ops.size(), 1u);
  // The world's warnings are what every subcommand prints (io::world_warnings).
  Scenario costly = door_scenario(door("", "human-open", "(increase (total-cost) 5)"), "costly");
  const auto w = quasar::io::world_warnings(quasar::io::load_world(costly));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("human action 'human-open' has a cost"), std::string::npos) << w[0];
}

}  // namespace
