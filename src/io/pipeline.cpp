// The scenario pipeline (see pipeline.hpp).
#include "io/pipeline.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/bits.hpp"
#include "common/checked.hpp"
#include "common/error.hpp"
#include "game/load.hpp"
#include "io/game_file.hpp"
#include "io/task_dfa.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"
#include "synth/registry.hpp"

namespace quasar::io {
namespace {

/// Lower case without blanks: "On(b0, l1)" and "on(b0,l1)" name one atom.
std::string canonical(std::string s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\t')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

bool RunResult::winning() const {
  if (regret) return regret->report().regret != dd::kInf;
  if (expected) return expected->initial_almost_sure;
  if (budget_probability) return !budget_probability->value().is_zero();
  if (admissible) return admissible->value.has_value();
  return solution && solution->initial_value() != dd::kInf;
}

bool RunResult::playable() const {
  // An admissible strategy plays where nothing wins (best effort: it keeps a cooperative
  // completion possible); admissible-winning has nothing when no strategy wins within B.
  if (admissible) return admissible->exists && !admissible->strategy.positions.empty();
  return winning();
}

double RunResult::total_seconds() const {
  double t = 0;
  for (const auto& [_, s] : times) t += s;
  return t;
}

game::AliasTable scenario_aliases(const Scenario& sc, const pddl::Task& task) {
  game::AliasTable al;
  if (sc.alias_pij) al = game::reference_aliases(task);
  for (const auto& [k, v] : sc.aliases) {
    // Silently redefining one of alias_pij's names would change the task's meaning
    // without a word: an error (the same definition is harmless).
    const auto it = al.find(k);
    if (it != al.end() && canonical(it->second) != canonical(v))
      throw Error(ErrorKind::usage, "alias '" + k + "=" + v + "' redefines '" + k + "=" +
                                        it->second +
                                        "' of alias_pij (--alias-pij); rename the alias or "
                                        "drop alias_pij");
    al[k] = v;
  }
  return al;
}

namespace {

/// Labels ("labels": {"b0": "A"}) must name objects of the problem: a label for a
/// misspelt object would silently draw nothing.
void check_labels(const Scenario& sc, const pddl::Task& task) {
  for (const auto& entry : sc.labels) {
    const std::string& object = entry.first;  // a lambda cannot capture a structured binding
    const bool known = std::any_of(task.objects.begin(), task.objects.end(), [&](const auto& o) {
      return canonical(o.name) == canonical(object);
    });
    if (known) continue;
    std::string names;
    for (const auto& o : task.objects) names += (names.empty() ? "" : ", ") + o.name;
    throw Error(
        ErrorKind::input, SourceLoc{sc.source, 0, 0},
        "\"labels\": \"" + object + "\" is not an object of the problem (objects: " + names + ")");
  }
}

}  // namespace

std::vector<std::string> world_warnings(const game::Arena& arena) {
  return arena.task.warnings;
}

game::Arena load_world(const Scenario& sc, const Deadline& deadline) {
  game::LoadOptions load_options;
  if (sc.weight) {
    if (!valid_weight(*sc.weight))
      throw Error(ErrorKind::usage, "the weighting factor must be an integer in [1, 2^53]");
    load_options.weight = *sc.weight;
  }
  load_options.numeric = sc.set;
  load_options.facts = sc.facts;
  load_options.arena.human.prefixes = sc.human_prefixes;
  load_options.arena.human.names = sc.human_names;
  load_options.arena.turns = game::parse_turn_model(sc.turns);
  load_options.arena.human_bound = sc.human_bound;
  load_options.arena.unit_costs = sc.unit_costs;
  load_options.translate.deadline = deadline;
  game::Arena arena = game::load_arena(sc.domain, sc.problem, load_options);
  check_labels(sc, arena.task);
  return arena;
}

namespace {

/// The solver the scenario asks for, checked (with its budget) before any work is done.
struct CheckedRequest {
  synth::SolverChoice choice;
  synth::BudgetChoice budget;
};

CheckedRequest check_request(const Scenario& sc) {
  synth::SolverRequest q;
  q.objective = sc.objective;
  q.engine = sc.engine;
  q.algorithm = sc.algorithm;
  q.store = sc.explicit_store;
  q.domain = sc.product;
  CheckedRequest c{synth::choose_solver(q), {}};
  c.budget = synth::check_budget(sc.objective, sc.budget, sc.budget_name, sc.reg_factor);
  return c;
}

/// The stochastic human's settings: only with the stochastic objectives, which need it.
void check_stochastic_settings(const Scenario& sc) {
  const bool stochastic = settings::is_stochastic(sc.objective);
  const std::string objective = settings::name(sc.objective);
  if (stochastic && sc.human_model == settings::HumanModel::adversarial)
    throw Error(ErrorKind::usage, "--objective " + objective +
                                      " is about a human who acts with known probabilities: "
                                      "it needs --human-model stochastic");
  if (!stochastic && sc.human_model == settings::HumanModel::stochastic)
    throw Error(ErrorKind::usage,
                "--human-model stochastic applies to --objective expected and probability (" +
                    objective + " ranges over every human behaviour)");
  if (!stochastic && (sc.intervention_probability || !sc.human_weights.empty()))
    throw Error(ErrorKind::usage,
                "--intervention-probability / \"human_weights\" describe the stochastic human "
                "(--objective expected or probability)");
  if (stochastic && sc.engine == synth::Engine::symbolic)
    throw Error(ErrorKind::usage, "--objective " + objective +
                                      " runs on the explicit engine only (no symbolic engine "
                                      "for the stochastic objectives yet)");
  if (stochastic && sc.algorithm && *sc.algorithm != Algorithm::vi)
    throw Error(ErrorKind::usage, "--objective " + objective +
                                      " has one algorithm (exact policy iteration); drop "
                                      "--algorithm");
  if (sc.objective == synth::Objective::probability && !sc.budget)
    throw Error(ErrorKind::usage, "--objective probability needs --budget B (the energy budget)");
  if (sc.objective == synth::Objective::probability && !sc.reg_factor.empty())
    throw Error(ErrorKind::usage, "--objective probability takes --budget, not --reg-factor");
  if (sc.objective == synth::Objective::expected && (sc.budget || !sc.reg_factor.empty()))
    throw Error(ErrorKind::usage,
                "--objective expected has no budget (use --objective probability --budget B)");
}

/// Stochastic objectives: the reachable product as an MDP under the human's distribution.
void solve_stochastic_run(RunResult& r, const game::ExploreOptions& explore_options,
                          const RunOptions& opt) {
  const Scenario& sc = r.scenario;
  r.human.intervention = sc.intervention_probability.value_or(Rational(1, 2));
  r.human.weights = sc.human_weights;
  r.human.validate(r.arena, sc.human_weights.empty()
                                ? "--intervention-probability"
                                : "the human weights (--human-weight / \"human_weights\")");
  {
    synth::PhaseTimer t(r.times, "product", nullptr);
    r.product = std::make_shared<game::ProductGame>(
        game::build_product(*r.game, r.dfa_view, explore_options));
    r.mdp =
        std::make_shared<synth::StochasticMdp>(synth::stochastic_mdp(*r.product, r.arena, r.human));
  }
  synth::StochasticOptions stochastic_options;
  stochastic_options.deadline = opt.deadline;
  {
    synth::PhaseTimer t(r.times, "solve", opt.progress);
    if (sc.objective == synth::Objective::expected)
      r.expected = synth::solve_expected(*r.mdp, stochastic_options);
    else
      r.budget_probability =
          synth::solve_budget_probability(*r.mdp, *sc.budget, stochastic_options);
  }
  if (!opt.verify) return;
  synth::PhaseTimer t(r.times, "verify", opt.progress);
  r.stochastic_check =
      r.expected
          ? synth::check_expected(*r.product, r.arena, r.human, *r.expected, opt.deadline)
          : synth::check_budget(*r.product, r.arena, r.human, *r.budget_probability, opt.deadline);
}

}  // namespace

std::string constant_atom_note(const std::string& atom, bool value) {
  return "the atom '" + atom + "' can never " +
         (value ? "be false (a static fact of the problem)" : "hold (no reachable state has it)") +
         "; it is read as " + (value ? "true" : "false");
}

ltlf::Dfa task_dfa(const Scenario& sc, const game::Arena& arena, dd::Manager& manager,
                   const Deadline& deadline, std::vector<std::pair<std::string, bool>>& constants) {
  ltlf::TranslateOptions translate_options;
  translate_options.backend = ltlf::parse_backend(sc.ltlf_backend);
  translate_options.empty_trace = ltlf::parse_empty_trace(sc.empty_trace);
  translate_options.deadline = deadline;
  // Syntax errors name the task (positions are within the formula text).
  ltlf::FormulaStore store;
  ltlf::ParseOptions parse_options;
  parse_options.source_name = "<task>";
  ltlf::Dfa dfa = ltlf::translate(store, ltlf::parse(store, sc.task, parse_options), manager,
                                  translate_options);
  const game::AliasTable aliases = scenario_aliases(sc, arena.task);
  // Well-formed atoms that no reachable state has (or static ones) are constants: the
  // task is solved with them fixed, and the result says so.
  std::vector<std::pair<std::size_t, bool>> fixed;
  const auto& props = dfa.propositions();
  for (std::size_t i = 0; i < props.size(); ++i) {
    bool resolves = true;
    try {
      game::resolve_proposition(arena.task, props[i], aliases);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::input) throw;
      resolves = false;
    }
    if (resolves) continue;
    const auto c = game::constant_proposition(arena.task, props[i], aliases);
    if (!c) continue;  // dfa_view reports it
    fixed.emplace_back(i, *c);
    constants.emplace_back(props[i], *c);
  }
  if (!fixed.empty()) dfa = ltlf::fix_propositions(dfa, fixed);
  return dfa;
}

namespace {

/// The task's DFA and its view on the world (the "dfa" phase).
void translate_task(RunResult& r, const RunOptions& opt) {
  dd::Options mo;
  mo.node_limit = opt.node_limit;
  r.manager = std::make_unique<dd::Manager>(mo);
  r.dfa = task_dfa(r.scenario, r.arena, *r.manager, opt.deadline, r.constant_props);
  r.dfa_view = game::dfa_view(r.dfa, r.arena.task, scenario_aliases(r.scenario, r.arena.task));
}

/// Bits of one product state: the solver's own count when it has one, else the DFA's and
/// the state variables' bits.
std::uint64_t product_bits(const RunResult& r) {
  const synth::EngineStats st = r.regret     ? r.regret->report().stats
                                : r.solution ? r.solution->engine_stats()
                                             : synth::EngineStats{};
  if (st.bool_vars) return *st.bool_vars;
  std::uint64_t b = bits_for(r.dfa.num_states());
  for (std::uint32_t d : r.arena.state_domain_sizes()) b += bits_for(d);
  return b;
}

/// The independent checker on the strategy (regret: when a budget exists).
void verify_run(RunResult& r, const RunOptions& opt) {
  synth::PhaseTimer t(r.times, "verify", opt.progress);
  const synth::CheckGame cg{*r.game, r.dfa_view};
  if (r.regret) {
    const synth::RegretReport& rep = r.regret->report();
    synth::RegretCheckOptions check_options;
    check_options.all_optimal = opt.all_optimal;
    check_options.deadline = opt.deadline;
    r.regret_check =
        synth::check_regret_strategy(cg, rep.budget, rep.regret, *r.regret, check_options);
    return;
  }
  synth::CheckOptions check_options;
  check_options.all_optimal = opt.all_optimal;
  check_options.deadline = opt.deadline;
  r.check = synth::check_solution(cg, *r.solution, check_options);
}

}  // namespace

// The scenario functions that read the solver registry live here, so that the scenario
// parser alone (scenario.cpp, as the fuzz target links it) needs no engine.
Algorithm resolved_algorithm(const Scenario& sc) {
  return sc.algorithm ? *sc.algorithm : synth::default_algorithm(sc.objective, sc.engine);
}

void settle_algorithm(Scenario& sc) {
  if (!sc.algorithm) return;
  const auto settled = synth::settle_algorithm(sc.objective, sc.engine, *sc.algorithm);
  if (!settled) return;
  sc.notes.push_back("the scenario's algorithm " + std::string(to_string(*sc.algorithm)) +
                     " has no solver for --objective " + to_string(sc.objective) + " on the " +
                     to_string(sc.engine) + " engine: using " + to_string(*settled) +
                     " (see quasar solve --list-engines)");
  sc.algorithm = settled;
}

std::unique_ptr<RunResult> run_pipeline(const Scenario& sc, const RunOptions& opt) {
  auto r = std::make_unique<RunResult>();
  r->scenario = sc;
  check_stochastic_settings(sc);
  // The stochastic objectives are not rows of the solver registry yet: their engine has its
  // own entry (solve_stochastic_run) after the shared translate / DFA / explore phases.
  const bool stochastic = settings::is_stochastic(sc.objective);
  std::optional<CheckedRequest> req;
  r->notes = sc.notes;
  if (!stochastic) {
    req = check_request(sc);
    r->solver = req->choice.row;
    r->scenario.algorithm = r->solver->algorithm;  // reports name the algorithm that ran
    r->notes.insert(r->notes.end(), req->choice.notes.begin(), req->choice.notes.end());
  }
  {
    synth::PhaseTimer t(r->times, "translate", opt.progress);
    r->arena = load_world(sc, opt.deadline);
  }
  opt.deadline.check("translation");
  {
    synth::PhaseTimer t(r->times, "dfa", opt.progress);
    translate_task(*r, opt);
  }
  if (stochastic) {
    game::ExploreOptions explore_options;
    explore_options.deadline = opt.deadline;
    explore_options.progress = opt.progress;
    {
      synth::PhaseTimer t(r->times, "explore", nullptr);  // game::explore reports its own phase
      r->game = std::make_shared<game::ExplicitGame>(game::explore(r->arena, explore_options));
    }
    solve_stochastic_run(*r, explore_options, opt);
    return r;
  }
  const synth::SolverRow& row = *req->choice.row;
  if (row.needs_game || opt.verify || opt.need_explicit_game) {
    synth::PhaseTimer t(r->times, "explore", nullptr);  // game::explore reports its own phase
    game::ExploreOptions explore_options;
    explore_options.deadline = opt.deadline;
    explore_options.progress = opt.progress;
    r->game = std::make_shared<game::ExplicitGame>(game::explore(r->arena, explore_options));
  }
  synth::SolveSettings ss;
  ss.objective = sc.objective;
  ss.tr = sc.tr;
  ss.order = sc.state_order.value_or(settings::StateOrder::automatic);
  ss.budget = req->budget;
  ss.count_graphs = opt.count_graphs;
  ss.admissible_ranking = opt.admissible_ranking;
  ss.utility_zero_code = opt.utility_zero_code;
  ss.deadline = opt.deadline;
  ss.node_limit = opt.node_limit;
  ss.progress = opt.progress;
  synth::SolveOutput out =
      synth::solve(req->choice, synth::SolveInput{r->arena, r->dfa, r->dfa_view, r->game}, ss);
  r->times.insert(r->times.end(), out.times.begin(), out.times.end());
  r->product = std::move(out.product);
  r->compact = std::move(out.compact);
  r->turn_game = std::move(out.turn_game);
  r->solution = std::move(out.solution);
  r->regret = std::move(out.regret);
  r->admissible = std::move(out.admissible);
  if (r->admissible) return r;
  r->bool_vars = product_bits(*r);
  const bool regret_without_budget = r->regret && r->regret->report().min_budget == dd::kInf;
  if (opt.verify && !regret_without_budget) verify_run(*r, opt);
  return r;
}

}  // namespace quasar::io
