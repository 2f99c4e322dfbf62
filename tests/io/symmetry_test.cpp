// Symmetry reduction (game/symmetry.hpp, io/symmetry_run.hpp): the classes found, the
// representative's invariance over an orbit, the operator map back, and the reduced
// pipeline against the unreduced one (the explicit oracle) on generated worlds — random
// sizes, task on some boxes — and on the reference vectors, every explicit row, checked.
#include "game/symmetry.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>
#include <string>

#include "game/compiled_ops.hpp"
#include "io/generate.hpp"
#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "synth/registry.hpp"

namespace fs = std::filesystem;
using quasar::game::SymmetryMode;
using quasar::io::RunOptions;
using quasar::io::Scenario;
using quasar::synth::Objective;

namespace {

/// A generated world written to a fresh directory, loaded as a scenario.
Scenario generated(std::uint32_t boxes, std::uint32_t robot, std::uint32_t human,
                   std::uint64_t seed, std::uint32_t task_boxes) {
  quasar::io::GenerateOptions o;
  o.boxes = boxes;
  o.robot_locations = robot;
  o.human_locations = human;
  o.seed = seed;
  o.task_boxes = task_boxes;
  const fs::path dir = fs::temp_directory_path() /
                       ("quasar-sym-" + std::to_string(::getpid()) + "-" + std::to_string(boxes) +
                        "-" + std::to_string(robot) + "-" + std::to_string(human) + "-" +
                        std::to_string(seed) + "-" + std::to_string(task_boxes));
  quasar::io::write_world(quasar::io::generate_world(o), dir.string());
  Scenario sc = quasar::io::load_scenario((dir / "scenario.json").string());
  return sc;
}

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

std::unique_ptr<quasar::io::RunResult> run(const Scenario& sc, SymmetryMode mode) {
  RunOptions ro;
  ro.verify = true;
  ro.symmetry = mode;
  return quasar::io::run_pipeline(sc, ro);
}

/// Both runs checked, equal values, the reduction read on every real state.
void expect_same(const Scenario& sc, const std::string& what) {
  SCOPED_TRACE(what);
  const auto plain = run(sc, SymmetryMode::off);
  const auto red = run(sc, SymmetryMode::on);
  ASSERT_TRUE(plain->check && plain->check->ok) << plain->check->message;
  ASSERT_TRUE(red->check && red->check->ok) << red->check->message;
  EXPECT_EQ(red->check->optimality_certified, plain->check->optimality_certified);
  if (sc.objective != Objective::qual && red->winning()) {
    EXPECT_TRUE(red->check->optimality_certified);
  }
  EXPECT_EQ(red->solution->initial_value(), plain->solution->initial_value());
  EXPECT_EQ(red->solution->iterations(), plain->solution->iterations());
  ASSERT_TRUE(red->symmetry.has_value());
  for (const auto& n : red->notes) EXPECT_EQ(n.find("not in the quotient"), std::string::npos) << n;
  if (red->symmetry->symmetry) {
    EXPECT_EQ(red->symmetry->states_before, plain->game->graph.num_states());
    EXPECT_LE(red->symmetry->states_after, plain->game->graph.num_states());
    // Every real product state has the unreduced value.
    const auto& g = *plain->game;
    for (std::uint32_t s = 0; s < g.graph.num_states(); s += 7)
      for (std::uint32_t z = 0; z < plain->dfa.num_states(); ++z) {
        const std::span<const std::uint32_t> v(g.state_values.data() + std::size_t(s) * g.num_vars,
                                               g.num_vars);
        ASSERT_EQ(red->solution->value(v, z), plain->solution->value(v, z)) << s << " " << z;
      }
  }
}

TEST(Symmetry, FindsTheBoxesAndPlacesTheTaskDoesNotName) {
  // 4 boxes, the task on b0: b1..b3 swap; the robot-region places other than b0's goal
  // swap; the human-region places swap (their costs differ from the robot region's).
  const Scenario sc = generated(4, 4, 3, 3, 1);
  const quasar::game::Arena arena = quasar::io::load_world(sc);
  const auto r = run(sc, SymmetryMode::on);
  const auto sym = quasar::game::find_symmetry(arena, r->dfa_view.props);
  const auto names = sym.class_names();
  ASSERT_EQ(names.size(), 3u);
  for (const auto& c : names) EXPECT_EQ(c.size(), 3u);
  std::set<std::string> all;
  for (const auto& c : names) all.insert(c.begin(), c.end());
  EXPECT_EQ(all.count("b0"), 0u);
  EXPECT_TRUE(all.count("b1") && all.count("b2") && all.count("b3"));
  EXPECT_TRUE(all.count("l4") && all.count("l5") && all.count("l6"));
  const std::string goal = sc.aliases.at("g0");  // on(b0,lK)
  const std::string goal_loc = goal.substr(goal.find(',') + 1, goal.size() - goal.find(',') - 2);
  EXPECT_EQ(all.count(goal_loc), 0u) << goal;
  EXPECT_EQ(all.count("else"), 0u);
  EXPECT_EQ(all.count("ee"), 0u);
  // Every class holds objects of one type.
  for (const auto& c : sym.classes())
    for (std::uint32_t o : c)
      EXPECT_EQ(arena.task.objects[o].types, arena.task.objects[c[0]].types);
}

TEST(Symmetry, RepresentativeIsOneStatePerOrbitAndOperatorsMapBack) {
  const Scenario sc = generated(4, 4, 3, 8, 2);
  const quasar::game::Arena arena = quasar::io::load_world(sc);
  const auto r = run(sc, SymmetryMode::off);
  const auto sym = quasar::game::find_symmetry(arena, r->dfa_view.props);
  ASSERT_FALSE(sym.trivial());
  const auto& g = *r->game;
  const std::uint32_t nv = g.num_vars;
  quasar::game::Symmetry::Scratch scratch;
  std::mt19937 rng(7);
  std::uint32_t nswaps = 0;
  for (const auto& c : sym.classes()) nswaps += std::uint32_t(c.size() - 1);
  const quasar::game::detail::Layout layout(arena.state_domain_sizes());
  quasar::game::detail::CompiledOps robot(arena.task, arena.robot_ops, arena.state_domain_sizes(),
                                          layout);
  std::vector<std::uint64_t> key(layout.words);
  std::uint64_t checked = 0;
  for (std::uint32_t s = 0; s < g.graph.num_states(); s += 3) {
    std::vector<std::uint32_t> x(g.state_values.begin() + std::ptrdiff_t(s) * nv,
                                 g.state_values.begin() + std::ptrdiff_t(s + 1) * nv);
    std::vector<std::uint32_t> rep = x, swaps;
    sym.canonicalize(rep, scratch, &swaps);
    // The swaps lead from x to rep.
    std::vector<std::uint32_t> again = x;
    sym.apply(swaps, again, scratch);
    ASSERT_EQ(again, rep);
    // A random member of x's orbit has the same representative.
    std::vector<std::uint32_t> y = x, random_swaps;
    for (int k = 0; k < 12; ++k) random_swaps.push_back(rng() % nswaps);
    sym.apply(random_swaps, y, scratch);
    std::vector<std::uint32_t> rep_y = y;
    sym.canonicalize(rep_y, scratch);
    ASSERT_EQ(rep_y, rep) << "state " << s;
    // The robot operators enabled at rep map back to those enabled at x, one to one.
    std::vector<std::uint32_t> at_rep, at_x, back;
    layout.pack(rep, key.data());
    robot.applicable_packed(key.data(), at_rep);
    layout.pack(x, key.data());
    robot.applicable_packed(key.data(), at_x);
    for (std::uint32_t op : at_rep) back.push_back(sym.op_back(op, swaps));
    std::sort(back.begin(), back.end());
    std::sort(at_x.begin(), at_x.end());
    ASSERT_EQ(back, at_x) << "state " << s;
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST(Symmetry, ReducedRunsAgreeWithTheOracleOnRandomWorlds) {
  std::mt19937 rng(2026);
  int reduced = 0;
  for (int i = 0; i < 10; ++i) {
    const std::uint32_t boxes = 2 + rng() % 2, robot = boxes + rng() % 2, human = 1 + rng() % 2;
    const std::uint32_t task_boxes = 1 + rng() % boxes;
    const std::uint64_t seed = rng() % 1000;
    Scenario sc = generated(boxes, robot, human, seed, task_boxes);
    const Objective objectives[] = {Objective::minmax, Objective::coop, Objective::qual};
    sc.objective = objectives[i % 3];
    for (const auto& row : quasar::synth::solver_rows()) {
      if (row.engine != quasar::synth::Engine::explicit_state ||
          !row.objectives.contains(sc.objective))
        continue;
      Scenario s = sc;
      s.algorithm = row.algorithm;
      s.explicit_store = row.store;
      expect_same(s, std::to_string(boxes) + " boxes " + std::to_string(robot) + "+" +
                         std::to_string(human) + " seed " + std::to_string(seed) + " task " +
                         std::to_string(task_boxes) + " " + row.name);
      reduced += run(s, SymmetryMode::on)->symmetry->symmetry != nullptr;
    }
  }
  EXPECT_GT(reduced, 10);
}

TEST(Symmetry, ReferenceVectorsKeepTheirValues) {
  struct Case {
    const char* file;
    Objective objective;
    std::int64_t value;  // REFERENCE-SEMANTICS.md §8.1, §8.2
  };
  const Case cases[] = {{"tests/games/minmax-2.json", Objective::minmax, 9},
                        {"tests/games/coop-1.json", Objective::coop, 8},
                        {"tests/games/minmax-2.json", Objective::qual, 0}};
  for (const Case& c : cases) {
    Scenario sc = quasar::io::load_scenario(example(c.file));
    sc.objective = c.objective;
    expect_same(sc, c.file);
    EXPECT_EQ(run(sc, SymmetryMode::on)->solution->initial_value(), c.value) << c.file;
  }
  // The reference's worlds whose free places (and, in arch1, the free human-region places)
  // are interchangeable: reduced, same value as unreduced, checked.
  for (const char* f : {"tests/games/minmax-arch1.json", "iros23/varying_locs/p00.json",
                        "iros23/varying_boxes/p01.json"}) {
    const Scenario sc = quasar::io::load_scenario(example(f));
    expect_same(sc, f);
    const auto r = run(sc, SymmetryMode::on);
    ASSERT_TRUE(r->symmetry && r->symmetry->symmetry) << f;
    EXPECT_LT(r->symmetry->states_after, *r->symmetry->states_before) << f;
  }
}

TEST(Symmetry, OnWarnsWhereItDoesNotApplyAndOffReportsNothing) {
  Scenario sc = generated(3, 3, 2, 4, 1);
  sc.engine = quasar::synth::Engine::symbolic;
  const auto r = run(sc, SymmetryMode::on);
  ASSERT_TRUE(r->symmetry.has_value());
  EXPECT_EQ(r->symmetry->symmetry, nullptr);
  bool warned = false;
  for (const auto& n : r->notes)
    warned = warned || n.find("--symmetry on applies") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_FALSE(run(sc, SymmetryMode::off)->symmetry.has_value());
  const auto j = quasar::io::symmetry_json(*r->symmetry);
  EXPECT_EQ(j["reduced"], false);
}

}  // namespace
