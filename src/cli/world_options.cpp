// Shared world and solver options (see world_options.hpp).
#include "cli/world_options.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "cli/resources.hpp"
#include "common/error.hpp"
#include "game/arena.hpp"
#include "game/parallel.hpp"
#include "io/solver_table.hpp"
#include "pddl/pddl.hpp"
#include "synth/regret.hpp"

namespace quasar::cli {

namespace {

/// The --domain help names the shipped domains' folder; it is looked up once per process,
/// not once per subcommand that registers the world options.
const std::string& shipped_domains_dir() {
  static const std::string dir = io::domains_dir();
  return dir;
}

}  // namespace

void add_world_options(CLI::App* app, WorldArgs& a, TaskUse task) {
  app->add_option("scenario", a.scenario_file,
                  "Scenario file (JSON); flags given on the command line override its settings");
  app->add_option("--domain", a.domain,
                  "PDDL domain file (default: the shipped franka-hri.pddl, or "
                  "franka-hri-alternating.pddl with --turns alternating, in " +
                      shipped_domains_dir() + ")");
  app->add_option("--problem", a.problem, "PDDL problem file");
  app->add_option("--task", a.task,
                  task == TaskUse::required
                      ? "LTLf task formula; atoms as \"on(b0,l1)\" or aliases"
                      : "LTLf task formula (optional here: adds the product with its DFA)");
  app->add_option("--alias", a.aliases,
                  "Proposition alias NAME=ATOM, e.g. p01=on(b0,l1) (repeatable)");
  app->add_flag("--alias-pij", a.alias_pij, "Define the reference's pij = on(bi,lj) aliases");
  app->add_option("--weight", a.weight,
                  "Weighting factor f: the domain's (weight) function (default: the problem's "
                  "value, else 3); an integer >= 1, exactly")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            // CLI11 reads a double, which rounds integers above 2^53: refuse those instead.
            char* end = nullptr;
            errno = 0;
            const long double v = std::strtold(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || errno == ERANGE || !(v >= 1) ||
                v != std::floor(v))
              return "the weighting factor must be an integer >= 1, got '" + text + "'";
            if (v > 9007199254740992.0L)
              return "the weighting factor must be at most 2^53 (9007199254740992), got '" + text +
                     "'";
            return "";
          },
          "INTEGER>=1"));
  app->add_option("--set", a.sets, "Static numeric function NAME=VALUE (repeatable)");
  app->add_option("--fact", a.facts,
                  "Static atom added to the problem's :init, e.g. 'top(l2)' (repeatable)");
  app->add_option("--turns", a.turns, "Turn model: reactive (default) | sequential | alternating");
  app->add_option("--human-bound", a.human_bound,
                  "Bound K on human interventions (a counter in the state)")
      ->check(integer_range(0, UINT32_MAX));
  app->add_option("--human-prefix", a.human_prefixes,
                  "Action-name prefix of human actions (repeatable; default \"human\")");
  app->add_option("--human-action", a.human_actions, "Action name of a human action (repeatable)");
  app->add_flag("--unit-costs", a.unit_costs, "Every robot action costs 1");
  app->add_option("--ltlf-backend", a.ltlf_backend, "LTLf translator: native (default) | mona");
  app->add_option("--empty-trace", a.empty_trace,
                  "Does the task's DFA accept the empty trace: reject (default) | accept (iff "
                  "the formula holds on it, as LTLf2DFA/MONA count it)");
}

void add_solver_options(CLI::App* app, SolverArgs& a) {
  app->add_option("--objective", a.objective,
                  settings::choices<settings::Objective>() +
                      " (default minmax; expected and probability: a stochastic human)");
  app->add_option("--human-model", a.human_model,
                  "adversarial (default) | stochastic: the human passes with probability 1 - P, "
                  "else applies an enabled intervention chosen by weight (--objective expected "
                  "or probability, which imply it)");
  app->add_option("--intervention-probability", a.intervention_probability,
                  "P of the stochastic human, a decimal or a fraction read exactly (default "
                  "0.5)");
  app->add_option("--human-weight", a.human_weights,
                  "SCHEMA=W: weight of a human action schema for the stochastic human "
                  "(default 1; W a decimal >= 0, repeatable)");
  app->add_option("--engine", a.engine,
                  settings::choices<settings::Engine>() +
                      " (default auto: a solver picked from the world's size, named on "
                      "stderr and in --json's engine_choice; docs/design.md)");
  app->add_option("--tr", a.tr,
                  "Symbolic transition relation: " + settings::choices<settings::TrMode>() +
                      " (default partitioned)");
  app->add_option("--algorithm", a.algorithm,
                  "Per engine, with the objectives each solves: " + io::algorithm_help() +
                      ". Regret: vi is the reference pipeline (G^u, G^br, all counts), fast "
                      "quasar's own (no G^u/G^br, regret-bounded Dijkstra on the product)");
  app->add_option("--product", a.product,
                  "Product states iterated over: full (every reachable game state x every DFA "
                  "state, the reference's iteration counts; default for vi) | reachable "
                  "(default for dijkstra and cost-layered)");
  app->add_option("--explicit-store", a.explicit_store,
                  "Explicit engine's game storage: compact (human responses generated per "
                  "post-robot state, product never built; default for vi) | graph (every "
                  "response and the product stored: the oracle; always used by dijkstra)");
  app->add_option("--threads", a.threads,
                  "Threads of the explicit pipeline's game exploration (both stores) and of "
                  "analyze's sweep points; default the machine's cores; results are the same "
                  "for every count")
      ->check(CLI::Range(1u, 1024u));
  app->add_option("--state-order", a.state_order,
                  "Symbolic engine's state-bit order: automatic (the boxes' bits interleaved "
                  "when there are more than 4 places per box; default) | by-variable | "
                  "interleaved");
}

io::Scenario world_scenario(const WorldArgs& a, const CLI::App& app, TaskUse task) {
  auto given = [&](const char* name) { return app.count(name) > 0; };
  io::Scenario sc;
  if (!a.scenario_file.empty()) sc = io::load_scenario(a.scenario_file);
  if (given("--domain")) sc.domain = a.domain;
  if (given("--problem")) sc.problem = a.problem;
  if (given("--task")) sc.task = a.task;
  if (sc.problem.empty())
    throw Error(ErrorKind::usage, "need a scenario file or --problem (see --help)");
  if (task == TaskUse::required && sc.task.empty())
    throw Error(ErrorKind::usage, "need a task: a scenario file or --task (see --help)");
  game::AliasTable flags;  // a name twice among the flags is an error; flags beat the file
  for (const auto& s : a.aliases) game::add_alias(flags, s);
  for (const auto& [k, v] : flags) sc.aliases[k] = v;
  if (a.alias_pij) sc.alias_pij = true;
  for (const auto& s : a.sets) {
    auto [k, v] = pddl::parse_numeric_assignment(s);
    sc.set[k] = v;
    // `--set weight=V` is the weighting factor too: the flag beats the file's "weight".
    if (k == "weight") {
      if (given("--weight"))
        throw Error(ErrorKind::usage, "--weight and --set weight=... both set the weight");
      sc.weight.reset();
    }
  }
  if (given("--weight") && given("--unit-costs"))
    throw Error(ErrorKind::usage,
                "--unit-costs makes every robot action cost 1, so --weight would have no effect");
  if (given("--human-prefix") || given("--human-action")) {
    sc.human_prefixes = a.human_prefixes;
    sc.human_names = a.human_actions;
  }
  for (const auto& f : a.facts) sc.facts.push_back(f);
  if (a.unit_costs) sc.unit_costs = true;
  if (given("--turns")) sc.turns = a.turns;
  if (given("--human-bound")) sc.human_bound = a.human_bound;
  if (given("--weight")) sc.weight = a.weight;
  if (given("--ltlf-backend")) sc.ltlf_backend = a.ltlf_backend;
  if (given("--empty-trace")) {
    if (a.empty_trace != "accept" && a.empty_trace != "reject")
      throw Error(ErrorKind::usage, "--empty-trace must be accept or reject");
    sc.empty_trace = a.empty_trace;
  }
  // The domain default depends on the turn model, so it is settled after the flags.
  if (sc.domain.empty()) sc.domain = io::default_domain(sc.turns);
  return sc;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "quasar: warning: " << w << '\n';
}

unsigned solver_threads(const SolverArgs& a) {
  return a.threads != 0 ? a.threads : game::detail::machine_threads();
}

void print_engine_choice(const io::RunResult& run) {
  if (run.engine_choice)
    std::cerr << "quasar: engine auto: " << run.engine_choice->choice.row->name << " ("
              << run.engine_choice->reason << ")\n";
}

void apply_human_model_options(const std::string& model, const std::string& probability,
                               const std::vector<std::string>& weights, const CLI::App& app,
                               io::Scenario& sc) {
  if (app.count("--human-model") > 0) sc.human_model = settings::parse<settings::HumanModel>(model);
  if (app.count("--intervention-probability") > 0)
    sc.intervention_probability = Rational::parse(probability, "--intervention-probability");
  for (const auto& spec : weights) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(ErrorKind::usage, "--human-weight '" + spec + "': write SCHEMA=W");
    std::string name = spec.substr(0, eq);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    sc.human_weights[name] = Rational::parse(spec.substr(eq + 1), "--human-weight " + name);
  }
}

void apply_solver_options(const SolverArgs& a, const CLI::App& app, io::Scenario& sc) {
  auto given = [&](const char* name) { return app.count(name) > 0; };
  if (given("--objective")) sc.objective = io::parse_objective(a.objective);
  apply_human_model_options(a.human_model, a.intervention_probability, a.human_weights, app, sc);
  if (given("--engine")) sc.engine = io::parse_engine(a.engine);
  if (given("--tr")) sc.tr = io::parse_tr(a.tr);
  if (given("--algorithm")) sc.algorithm = io::parse_algorithm(a.algorithm);
  // A changed engine or objective without an algorithm: the scenario's algorithm stays if
  // it applies, else the registry says which one replaces it (and the run notes it).
  if ((given("--engine") || given("--objective")) && !given("--algorithm"))
    io::settle_algorithm(sc);
  if (given("--tr") && sc.engine != synth::Engine::symbolic)
    throw Error(ErrorKind::usage,
                "--tr applies to the symbolic engine only (add --engine symbolic)");
  if (given("--product")) sc.product = settings::parse<settings::ProductDomain>(a.product);
  if (given("--explicit-store"))
    sc.explicit_store = settings::parse<settings::ExplicitStore>(a.explicit_store);
  if (given("--state-order")) {
    if (sc.engine != synth::Engine::symbolic)
      throw Error(ErrorKind::usage,
                  "--state-order applies to the symbolic engine only (add --engine symbolic)");
    sc.state_order = settings::parse<settings::StateOrder>(a.state_order);
  }
}

void apply_budget_options(std::int64_t budget, const std::string& reg_factor, const CLI::App& app,
                          io::Scenario& sc) {
  const bool given_budget = app.count("--budget") > 0, given_factor = app.count("--reg-factor") > 0;
  synth::check_budget_or_factor(given_budget, given_factor, "--budget", "--reg-factor");
  if (given_budget) {
    sc.budget = budget;
    sc.budget_name = "--budget";
    sc.reg_factor.clear();  // the flag overrides the scenario's choice
  }
  if (given_factor) {
    sc.reg_factor = reg_factor;
    sc.budget.reset();
  }
}

}  // namespace quasar::cli
