// --threads through the pipeline: every explicit row gives the same result (the whole result
// JSON but its times) and the same strategy with 1, 2 and 4 threads, on reference worlds.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "io/pipeline.hpp"
#include "io/report.hpp"
#include "io/scenario.hpp"

namespace {

using quasar::io::RunOptions;
using quasar::io::Scenario;

std::string example(const std::string& rel) {
  return std::string(QUASAR_SOURCE_DIR) + "/examples/" + rel;
}

nlohmann::json without_times(nlohmann::json j) {
  j.erase("time_s");
  return j;
}

TEST(ThreadsPipeline, SameResultsForEveryThreadCount) {
  struct Case {
    const char* file;
    quasar::synth::Objective objective;
    std::optional<quasar::io::Algorithm> algorithm;
    std::optional<quasar::settings::ExplicitStore> store;
  };
  using O = quasar::synth::Objective;
  using A = quasar::io::Algorithm;
  using S = quasar::settings::ExplicitStore;
  for (const Case& c :
       std::vector<Case>{{"iros23/varying_locs/p00.json", O::minmax, A::vi, S::compact},
                         {"iros23/varying_locs/p00.json", O::minmax, A::vi, S::graph},
                         {"iros23/varying_boxes/p01.json", O::minmax, A::dijkstra, std::nullopt},
                         {"tests/games/minmax-arch1.json", O::coop, A::vi, S::compact},
                         {"tests/bounded/qual-1.json", O::qual, A::vi, S::compact},
                         {"iros23/varying_locs/p00.json", O::regret, A::fast, std::nullopt}}) {
    SCOPED_TRACE(std::string(c.file) + " " + quasar::settings::name(c.objective));
    Scenario sc = quasar::io::load_scenario(example(c.file));
    sc.objective = c.objective;
    sc.engine = quasar::synth::Engine::explicit_state;
    sc.algorithm = c.algorithm;
    sc.explicit_store = c.store;
    RunOptions ro;
    ro.verify = true;
    ro.threads = 1;
    const auto one = quasar::io::run_pipeline(sc, ro);
    const nlohmann::json expected = without_times(quasar::io::result_json(*one));
    for (unsigned threads : {2u, 4u}) {
      ro.threads = threads;
      const auto r = quasar::io::run_pipeline(sc, ro);
      EXPECT_EQ(without_times(quasar::io::result_json(*r)), expected) << threads;
      if (one->game && r->game) {
        EXPECT_EQ(r->game->state_values, one->game->state_values) << threads;
        EXPECT_EQ(r->game->graph.resp_target, one->game->graph.resp_target) << threads;
      }
    }
  }
}

}  // namespace
