// `quasar export` — write the product game of a scenario in another tool's format
// (PRISM-games: `--format prism`). World options as for `solve`; the work is in
// io::run_pipeline and io::prism_model.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/resources.hpp"
#include "cli/world_options.hpp"
#include "common/error.hpp"
#include "io/pipeline.hpp"
#include "io/prism.hpp"
#include "io/strategy_writer.hpp"

namespace quasar::cli {
namespace {

struct ExportArgs {
  WorldArgs world;
  std::string format = "prism";
  std::string out;
  LimitArgs limits;
};

int run_export(const ExportArgs& a, CLI::App* app) {
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  // The reachable product, solved by the fastest exact engine so that the model's header
  // can state the min budget PRISM-games should reproduce.
  check_run_files({{a.out, "--out"}}, scenario_inputs(sc));
  sc.objective = synth::Objective::minmax;
  sc.engine = synth::Engine::explicit_state;
  sc.algorithm = io::Algorithm::dijkstra;
  sc.product = settings::ProductDomain::reachable;
  io::RunOptions ro;
  ro.deadline = apply_limits(a.limits, *app);
  ro.verify = false;
  ro.need_explicit_game = true;
  const std::unique_ptr<io::RunResult> r = io::run_pipeline(sc, ro);
  print_warnings(io::world_warnings(r->arena));
  print_warnings(r->notes);  // what resolving the settings changed
  const std::string text = io::prism_model(*r);
  ro.deadline.check("export");
  if (a.out.empty() || a.out == "-") {
    std::cout << text;
  } else {
    io::write_file_atomic(a.out, text);
    std::cerr << "quasar: wrote " << a.out << " (" << io::kPrismGamesVersion << " smg)\n";
  }
  return 0;
}

}  // namespace

Command register_export(CLI::App& root) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* app = root.add_subcommand(
      "export",
      "Write the product game (robot vs. human x task DFA) for another tool: --format prism "
      "gives a PRISM-games smg model (players robot and human, reward structure \"cost\", "
      "label \"goal\"); <<robot>> R{\"cost\"}min=? [ F \"goal\" ] is the min budget");
  add_world_options(app, args->world, TaskUse::required);
  app->add_option("--format", args->format, "prism (PRISM-games 3.2 smg model; default)")
      ->check(CLI::IsMember({"prism"}));
  app->add_option("--out", args->out, "Output file (default: stdout); written atomically");
  add_limit_options(app, args->limits, false);
  return Command{app, [args, app] { return run_export(*args, app); }};
}

}  // namespace quasar::cli
