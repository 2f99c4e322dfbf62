// The engine comparison driven by the solver registry: every row that solves an objective
// runs through the pipeline (io::run_pipeline → synth::solve) on the same scenario and must
// give the oracle's value and pass the checker. A row added to the table is compared here
// without a line of this file changing.
#include <gtest/gtest.h>

#include <string>

#include "io/pipeline.hpp"
#include "io/scenario.hpp"
#include "synth/registry.hpp"

namespace {

using quasar::io::RunOptions;
using quasar::io::Scenario;
using quasar::synth::Objective;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

/// The value of `sc` on `row` (regret: the regret), with the checker's verdict asserted.
std::int64_t value_on(Scenario sc, const quasar::synth::SolverRow& row) {
  sc.engine = row.engine;
  sc.algorithm = row.algorithm;
  sc.explicit_store = row.store;
  RunOptions ro;
  ro.verify = true;
  const auto r = quasar::io::run_pipeline(sc, ro);
  EXPECT_EQ(r->solver, &row);
  if (r->regret) {
    EXPECT_TRUE(r->regret_check && r->regret_check->ok);
    return r->regret->report().regret;
  }
  EXPECT_TRUE(r->check && r->check->ok) << (r->check ? r->check->message : "no check");
  return r->solution->initial_value();
}

TEST(RegistryPipeline, EveryRowAgreesWithTheOracle) {
  struct Case {
    const char* file;
    Objective objective;
    std::int64_t value;  // the reference's (REFERENCE-SEMANTICS.md §8.1, §8.2)
  };
  const Case cases[] = {{"tests/games/minmax-2.json", Objective::minmax, 9},
                        {"tests/games/coop-1.json", Objective::coop, 8},
                        {"tests/games/minmax-2.json", Objective::qual, 0},
                        {"tests/regret/regret-f2.json", Objective::regret, 7}};
  for (const Case& c : cases) {
    Scenario sc = quasar::io::load_scenario(example(c.file));
    sc.objective = c.objective;
    int rows = 0;
    for (const auto& row : quasar::synth::solver_rows()) {
      if (!row.objectives.contains(c.objective)) continue;
      SCOPED_TRACE(std::string(c.file) + " " + row.name);
      EXPECT_EQ(value_on(sc, row), c.value);
      ++rows;
    }
    EXPECT_GE(rows, 3) << c.file;
  }
}

}  // namespace
