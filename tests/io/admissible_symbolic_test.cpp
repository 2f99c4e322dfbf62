// The symbolic admissible engine (row "admissible-symbolic") against the explicit one: on
// reference worlds and random tasks, every objective and several budgets, the same values
// and the same permissive strategy (positions and moves), certified by the checker.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "synth/admissible_check.hpp"
#include "synth/registry.hpp"

namespace {

using quasar::io::RunOptions;
using quasar::io::Scenario;
using quasar::synth::Objective;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

std::unique_ptr<quasar::io::RunResult> run(Scenario sc, quasar::synth::Engine engine) {
  sc.engine = engine;
  RunOptions ro;
  ro.verify = false;
  return quasar::io::run_pipeline(sc, ro);
}

bool same_strategy(const quasar::synth::PermissiveStrategy& a,
                   const quasar::synth::PermissiveStrategy& b) {
  if (a.positions != b.positions || a.moves.size() != b.moves.size()) return false;
  for (std::size_t i = 0; i < a.moves.size(); ++i) {
    if (a.moves[i].size() != b.moves[i].size()) return false;
    for (std::size_t j = 0; j < a.moves[i].size(); ++j)
      if (a.moves[i][j].edge != b.moves[i][j].edge ||
          a.moves[i][j].successors != b.moves[i][j].successors)
        return false;
  }
  return true;
}

/// Both engines on `sc` for the three objectives at B = budget (nullopt: 1.25 x min).
int compare(Scenario sc, std::optional<std::int64_t> budget) {
  int compared = 0;
  for (Objective o :
       {Objective::admissible, Objective::admissible_winning, Objective::best_effort}) {
    sc.objective = o;
    sc.budget = budget;
    const auto e = run(sc, quasar::synth::Engine::explicit_state);
    const auto s = run(sc, quasar::synth::Engine::symbolic);
    EXPECT_STREQ(s->solver->name, "admissible-symbolic");
    EXPECT_EQ(s->admissible->budget, e->admissible->budget);
    EXPECT_EQ(s->admissible->value, e->admissible->value);
    EXPECT_EQ(s->admissible->coop_value, e->admissible->coop_value);
    EXPECT_EQ(s->admissible->exists, e->admissible->exists);
    EXPECT_TRUE(same_strategy(s->admissible->strategy, e->admissible->strategy))
        << quasar::settings::name(o);
    const auto check =
        quasar::synth::check_admissible(*s->turn_game, s->admissible->objective,
                                        s->admissible->budget, false, s->admissible->strategy);
    EXPECT_TRUE(check.ok) << check.message;
    ++compared;
  }
  return compared;
}

TEST(AdmissibleSymbolic, ReferenceWorldsAgreeWithExplicit) {
  int compared = 0;
  for (const char* f : {"iros23/simple_problem.json", "iros23/varying_boxes/p00.json",
                        "iros23/varying_boxes/p01.json", "iros23/varying_locs/p00.json",
                        "iros23/varying_locs/p01.json"}) {
    SCOPED_TRACE(f);
    const Scenario sc = quasar::io::load_scenario(example(f));
    compared += compare(sc, std::nullopt);
    compared += compare(sc, 20);  // below the min budget on most: no winning strategy
  }
  EXPECT_EQ(compared, 30);
}

TEST(AdmissibleSymbolic, RandomTasksAgreeWithExplicit) {
  const Scenario base = quasar::io::load_scenario(example("iros23/simple_problem.json"));
  const char* atoms[] = {"p00", "p01", "p06"};
  std::mt19937_64 rng(23);
  int compared = 0;
  for (int i = 0; i < 12; ++i) {
    Scenario sc = base;
    const std::string a = atoms[rng() % 3], b = atoms[rng() % 3];
    sc.task = i % 3 == 0   ? "F(" + a + ")"
              : i % 3 == 1 ? "F(" + a + " & F(" + b + "))"
                           : "F(" + a + ") & F(" + b + ")";
    SCOPED_TRACE(sc.task);
    compared += compare(sc, std::int64_t(rng() % 25));
  }
  EXPECT_EQ(compared, 36);
}

}  // namespace
