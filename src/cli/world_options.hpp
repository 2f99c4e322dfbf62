// The options every world-loading subcommand shares (solve, game, and the ones that come
// after them), and the one path from a scenario file plus flags to an io::Scenario:
// the file is read first, every flag the user gave overrides it, and the defaults are the
// library's (io::Scenario, io::default_domain). Subcommands add only their own options.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/pipeline.hpp"
#include "io/scenario.hpp"

namespace CLI {
class App;
}

namespace quasar::cli {

/// The world: which PDDL files, which task, how actions are split and costed.
struct WorldArgs {
  std::string scenario_file;
  std::string domain, problem, task;
  std::vector<std::string> aliases, sets, facts, human_prefixes, human_actions;
  bool alias_pij = false, unit_costs = false;
  double weight = 0;
  std::string turns, ltlf_backend, empty_trace;
  std::uint32_t human_bound = 0;
};

/// Whether a subcommand needs a task formula (solve) or can do without one (game).
enum class TaskUse { required, optional };

/// Registers the world options (and the positional scenario file) on `app`.
void add_world_options(CLI::App* app, WorldArgs& args, TaskUse task);

/// Which synthesis problem to solve and how: objective, engine, relation, algorithm.
struct SolverArgs {
  std::string objective, engine, tr, algorithm, product, explicit_store;
  std::string state_order;
  std::string human_model, intervention_probability;
  std::vector<std::string> human_weights;
  unsigned threads = 0;  ///< --threads; 0 = not given (the machine's cores)
};

/// The explicit pipeline's thread count: --threads, else the machine's cores.
unsigned solver_threads(const SolverArgs& args);

/// Registers the solver options on `app`.
void add_solver_options(CLI::App* app, SolverArgs& args);

/// Scenario file (if given) + every world flag given on `app` (flags override the file).
/// Throws Error(usage) when the problem (or a required task) is missing.
io::Scenario world_scenario(const WorldArgs& args, const CLI::App& app, TaskUse task);

/// Prints each warning on stderr as "quasar: warning: ...". Every subcommand that builds a
/// world prints io::world_warnings of it this way (and lists them under --json).
void print_warnings(const std::vector<std::string>& warnings);
/// One stderr line when `--engine auto` picked the solver: which and why.
void print_engine_choice(const io::RunResult& run);

/// The stochastic human's flags (--human-model, --intervention-probability, --human-weight
/// SCHEMA=W, each read exactly) applied to `sc`: one reader for solve, play and export.
void apply_human_model_options(const std::string& model, const std::string& probability,
                               const std::vector<std::string>& weights, const CLI::App& app,
                               io::Scenario& sc);

/// Applies the solver flags given on `app` to `sc` (flags override the file).
void apply_solver_options(const SolverArgs& args, const CLI::App& app, io::Scenario& sc);

/// --budget / --reg-factor onto the scenario, as every subcommand that solves reads them: not
/// both, and a flag overrides the file's choice of either.
void apply_budget_options(std::int64_t budget, const std::string& reg_factor, const CLI::App& app,
                          io::Scenario& sc);

}  // namespace quasar::cli
