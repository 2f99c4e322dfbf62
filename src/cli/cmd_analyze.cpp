// `quasar analyze` — what if: the min budget and cooperative value per human bound K, the
// regret per budget B, the min budget per top-level conjunct of the task. All the work is
// in io::analyze (one solve per point).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.hpp"
#include "cli/world_options.hpp"
#include "common/error.hpp"
#include "common/limits.hpp"
#include "io/analyze.hpp"

namespace quasar::cli {
namespace {

struct AnalyzeArgs {
  WorldArgs world;
  SolverArgs solver;
  std::uint32_t max_human_bound = 10;
  std::string timeout;  ///< as written: the one duration reader (parse_timeout); "" = none
  bool json = false;
};

int run_analyze(const AnalyzeArgs& a, CLI::App* app) {
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  apply_solver_options(a.solver, *app, sc);
  io::AnalyzeOptions o;
  o.max_human_bound = a.max_human_bound;
  if (app->count("--timeout"))
    o.deadline = Deadline::after_seconds(parse_timeout(a.timeout, "--timeout"));
  const io::Analysis r = io::analyze(sc, o);
  if (a.json)
    std::cout << io::analysis_json(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
              << std::endl;
  else
    std::cout << (sc.name.empty() ? std::string() : "scenario: " + sc.name + "\n")
              << io::format_analysis(r);
  return 0;
}

}  // namespace

Command register_analyze(CLI::App& root) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* app = root.add_subcommand(
      "analyze",
      "What if: min budget and cooperative value per human bound K, regret per budget B, "
      "min budget per top-level conjunct of the task (one solve per point)");
  add_world_options(app, args->world, TaskUse::required);
  add_solver_options(app, args->solver);
  app->add_option("--max-human-bound", args->max_human_bound,
                  "Largest human bound K of the sweep (default 10; it stops at the first K "
                  "with no winning strategy)");
  app->add_option("--timeout", args->timeout,
                  "Time limit in seconds for the whole sweep (a finite number > 0, as in solve)")
      ->type_name("SECONDS");
  app->add_flag("--json", args->json,
                "One JSON object: by_human_bound, by_budget, by_goal (docs/formats.md)");
  return Command{app, [args, app] { return run_analyze(*args, app); }};
}

}  // namespace quasar::cli
