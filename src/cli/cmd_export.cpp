// `quasar export` — write the product game of a scenario in another tool's format
// (PRISM-games: `--format prism`). World options as for `solve`; the work is in
// io::run_pipeline and io::prism_model.
#include <CLI/CLI.hpp>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/resources.hpp"
#include "cli/world_options.hpp"
#include "common/error.hpp"
#include "io/pipeline.hpp"
#include "io/prism.hpp"
#include "io/prism_stochastic.hpp"
#include "io/strategy_writer.hpp"

namespace quasar::cli {
namespace {

struct ExportArgs {
  WorldArgs world;
  std::string format = "prism";
  std::string out;
  LimitArgs limits;
  std::string human_model, intervention_probability;
  std::vector<std::string> human_weights;
  std::int64_t budget = 0;
};

/// The stochastic human's model: `mdp` (language, optionally over the energy spent up to
/// --budget) or the explicit files in --out DIR.
int export_stochastic(const ExportArgs& a, CLI::App* app, io::Scenario sc) {
  if (a.format == "prism-explicit" && (a.out.empty() || a.out == "-"))
    throw Error(ErrorKind::usage, "--format prism-explicit writes files: give --out DIR");
  if (a.format == "prism-explicit" && app->count("--budget"))
    throw Error(ErrorKind::usage, "--budget applies to --format prism (the language form)");
  sc.objective = synth::Objective::expected;
  sc.engine = synth::Engine::explicit_state;
  sc.algorithm = io::Algorithm::vi;
  sc.budget.reset();
  sc.reg_factor.clear();
  io::RunOptions ro;
  ro.deadline = apply_limits(a.limits, *app);
  ro.verify = false;
  const std::unique_ptr<io::RunResult> r = io::run_pipeline(sc, ro);
  print_warnings(io::world_warnings(r->arena));
  if (a.format == "prism-explicit") {
    const auto files = io::prism_explicit_files(*r);
    ro.deadline.check("export");
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) throw Error(ErrorKind::io, "--out " + a.out + ": " + ec.message());
    for (const auto& [suffix, text] : files)
      io::write_file_atomic(a.out + "/model." + suffix, text);
    std::cerr << "quasar: wrote " << a.out << "/model.{tra,trew,sta,lab} (PRISM explicit mdp)\n";
    return 0;
  }
  std::optional<std::int64_t> budget;
  if (app->count("--budget")) budget = a.budget;
  const std::string text = io::prism_mdp_model(*r, budget);
  ro.deadline.check("export");
  if (a.out.empty() || a.out == "-") {
    std::cout << text;
  } else {
    io::write_file_atomic(a.out, text);
    std::cerr << "quasar: wrote " << a.out << " (PRISM mdp)\n";
  }
  return 0;
}

int run_export(const ExportArgs& a, CLI::App* app) {
  io::Scenario sc = world_scenario(a.world, *app, TaskUse::required);
  apply_human_model_options(a.human_model, a.intervention_probability, a.human_weights, *app, sc);
  const bool stochastic =
      sc.human_model == settings::HumanModel::stochastic || settings::is_stochastic(sc.objective);
  if (!stochastic && (a.format == "prism-explicit" || app->count("--budget") ||
                      sc.intervention_probability || !sc.human_weights.empty()))
    throw Error(ErrorKind::usage,
                "--format prism-explicit, --budget, --intervention-probability and "
                "--human-weight export the stochastic human (add --human-model stochastic)");
  if (stochastic) {
    if (sc.human_model == settings::HumanModel::adversarial)
      throw Error(ErrorKind::usage, "the scenario's objective needs --human-model stochastic");
    sc.human_model.reset();
    if (a.format != "prism-explicit") check_run_files({{a.out, "--out"}}, scenario_inputs(sc));
    return export_stochastic(a, app, sc);
  }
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
  app->add_option("--format", args->format,
                  "prism (PRISM-games 3.2 smg model; with --human-model stochastic a PRISM mdp; "
                  "default) | prism-explicit (the stochastic mdp as .tra/.trew/.sta/.lab files "
                  "in --out DIR)")
      ->check(CLI::IsMember({"prism", "prism-explicit"}));
  app->add_option("--out", args->out,
                  "Output file (default: stdout), or folder for prism-explicit; written "
                  "atomically");
  app->add_option("--human-model", args->human_model,
                  "adversarial (default: the smg) | stochastic (the mdp: the human passes with "
                  "probability 1 - P, else picks an enabled intervention by weight)");
  app->add_option("--intervention-probability", args->intervention_probability,
                  "P of the stochastic human, read exactly (default 0.5)");
  app->add_option("--human-weight", args->human_weights,
                  "SCHEMA=W: weight of a human action schema (default 1; repeatable)");
  app->add_option("--budget", args->budget,
                  "Stochastic mdp: add the energy spent e <= B as a variable, so that Pmax=? [ F "
                  "\"goal\" ] is the probability to finish within B")
      ->check(integer_range(0, io::kMaxBudget));
  add_limit_options(app, args->limits, false);
  return Command{app, [args, app] { return run_export(*args, app); }};
}

}  // namespace quasar::cli
