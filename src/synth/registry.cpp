// The solver registry (see registry.hpp): the table, the choice of a row, and the solve
// functions of the built-in engines (each a thin adapter over its engine's own entry point).
#include "synth/registry.hpp"

#include <array>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "synth/admissible_symbolic.hpp"
#include "synth/compact.hpp"
#include "synth/explicit.hpp"
#include "synth/full_product.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::synth {

PhaseTimer::PhaseTimer(PhaseTimes& times, std::string name, Progress* progress)
    : times_(times), name_(std::move(name)) {
  if (progress) progress->phase(name_);
  start_ = std::chrono::steady_clock::now();
}

PhaseTimer::~PhaseTimer() {
  const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start_;
  times_.emplace_back(name_, d.count());
}

SymbolicOptions symbolic_options(const SolveSettings& s, SymbolicAlgorithm algorithm) {
  SymbolicOptions options;
  options.objective = s.objective;
  options.tr = s.tr;
  options.algorithm = algorithm;
  options.domain = s.domain;
  options.order = s.order == settings::StateOrder::by_variable   ? game::StateOrder::by_variable
                  : s.order == settings::StateOrder::interleaved ? game::StateOrder::interleaved
                                                                 : game::StateOrder::automatic;
  options.relations = s.relations;
  options.human_parts = s.human_parts;
  options.deadline = s.deadline;
  options.node_limit = s.node_limit;
  options.progress = s.progress;
  return options;
}

namespace {

game::ExploreOptions explore_options(const SolveSettings& s) {
  game::ExploreOptions explore_options;
  explore_options.deadline = s.deadline;
  explore_options.progress = s.progress;
  explore_options.symmetry = s.symmetry;
  explore_options.threads = s.threads;
  return explore_options;
}

/// Explicit engine on the materialized game and product (value iteration or Dijkstra).
void solve_graph_store(const SolveInput& in, const SolveSettings& s, SolveOutput& out,
                       ExplicitAlgorithm algorithm) {
  const bool full = s.domain == ProductDomain::full;
  {
    // build_product reports its own phase; full_product does not.
    PhaseTimer t(out.times, "product", full ? s.progress : nullptr);
    out.product = std::make_shared<game::ProductGame>(
        full ? full_product(*in.game, in.dfa_view, s.deadline)
             : game::build_product(*in.game, in.dfa_view, explore_options(s)));
  }
  PhaseTimer t(out.times, "solve", s.progress);
  ExplicitOptions explicit_options;
  explicit_options.algorithm = algorithm;
  explicit_options.deadline = s.deadline;
  explicit_options.progress = s.progress;
  out.solution = solve_explicit(in.game, out.product, s.objective, explicit_options);
}

void solve_explicit_vi(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  solve_graph_store(in, s, out, ExplicitAlgorithm::value_iteration);
}

void solve_explicit_dijkstra(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  solve_graph_store(in, s, out, ExplicitAlgorithm::dijkstra);
}

void solve_explicit_compact(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  {
    // build_compact_game reports its own phase.
    PhaseTimer t(out.times, "explore (compact)", nullptr);
    out.compact =
        std::make_shared<game::CompactGame>(game::build_compact_game(in.arena, explore_options(s)));
  }
  PhaseTimer t(out.times, "solve", s.progress);
  CompactOptions compact_options;
  compact_options.full_product = s.domain == ProductDomain::full;
  compact_options.deadline = s.deadline;
  compact_options.progress = s.progress;
  out.solution = solve_compact(out.compact, in.dfa_view, s.objective, compact_options);
}

void solve_symbolic_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out,
                        SymbolicAlgorithm algorithm) {
  PhaseTimer t(out.times, "solve", s.progress);
  const SymbolicOptions options = symbolic_options(s, algorithm);
  out.solution = solve_symbolic(in.arena, in.dfa, in.dfa_view.props, options);
  if (out.solution->initial_value() == kOverflowCost) throw value_overflow_error("symbolic engine");
}

void solve_symbolic_vi(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  solve_symbolic_row(in, s, out, SymbolicAlgorithm::value_iteration);
}

void solve_symbolic_cost_layered(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  solve_symbolic_row(in, s, out, SymbolicAlgorithm::cost_layered);
}

RegretOptions regret_options(const SolveSettings& s, Engine engine, RegretAlgorithm algorithm) {
  RegretOptions o;
  o.budget = s.budget;
  o.engine = engine;
  o.tr = s.tr;
  o.algorithm = algorithm;
  o.count_graphs = s.count_graphs;
  o.utility_zero_code = s.utility_zero_code;
  o.deadline = s.deadline;
  o.node_limit = s.node_limit;
  o.progress = s.progress;
  return o;
}

void solve_regret_vi(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  PhaseTimer t(out.times, "solve", s.progress);
  const RegretInput ri{in.arena, in.dfa, in.dfa_view, in.game};
  out.regret = solve_regret_explicit(
      ri, regret_options(s, Engine::explicit_state, RegretAlgorithm::reference));
}

void solve_regret_fast_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  PhaseTimer t(out.times, "solve", s.progress);
  const RegretInput ri{in.arena, in.dfa, in.dfa_view, in.game};
  out.regret =
      solve_regret_fast(ri, regret_options(s, Engine::explicit_state, RegretAlgorithm::fast));
}

void solve_regret_symbolic_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  PhaseTimer t(out.times, "solve", s.progress);
  const RegretInput ri{in.arena, in.dfa, in.dfa_view, in.game};
  out.regret =
      solve_regret_symbolic(ri, regret_options(s, Engine::symbolic, RegretAlgorithm::reference));
}

/// Admissible objectives: the reachable product as a turn-based game, solved within the
/// budget (or ceil(reg_factor x min budget)).
void solve_admissible_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  {
    PhaseTimer t(out.times, "product", nullptr);
    out.product = std::make_shared<game::ProductGame>(
        game::build_product(*in.game, in.dfa_view, explore_options(s)));
    out.turn_game = std::make_shared<game::TurnGame>(game::product_turn_game(*out.product));
  }
  PhaseTimer t(out.times, "solve", s.progress);
  AdmissibleOptions ao;
  ao.objective = admissible_objective(s.objective);
  ao.ranking = s.admissible_ranking;
  // B from the engine's own min-max sweep (no separate sweep for the min budget).
  const BudgetChoice choice = s.budget;
  if (ao.ranking == AdmissibleRanking::plain)
    ao.budget_of = [choice](std::optional<std::int64_t> min) {
      return admissible_budget(min, choice);
    };
  ao.count_unrolled = s.count_graphs;
  ao.deadline = s.deadline;
  out.admissible = solve_admissible(*out.turn_game, ao);
}

using O = Objective;
using A = Algorithm;
constexpr auto kVi =
    "value-iteration rounds until no value changes (on the full product: "
    "the reference's count)";

// The order is --list-engines'; within one engine and objective the first row that fits a
// request is chosen when it names neither algorithm nor store, unless another is_default.
const std::array<SolverRow, 14> kRows{{
    {.name = "explicit-compact",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::compact,
     .objectives = {O::minmax, O::coop, O::qual},
     .is_default = true,
     .default_domain = ProductDomain::full,
     .takes_domain = true,
     .iterations = kVi,
     .summary = "value iteration; human responses generated per post-robot state, no product "
                "stored",
     .solve = solve_explicit_compact},
    {.name = "explicit-vi",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::graph,
     .objectives = {O::minmax, O::coop, O::qual},
     .default_domain = ProductDomain::full,
     .takes_domain = true,
     .needs_game = true,
     .iterations = kVi,
     .summary = "value iteration on the materialized game and product (the oracle)",
     .solve = solve_explicit_vi},
    {.name = "explicit-dijkstra",
     .engine = Engine::explicit_state,
     .algorithm = A::dijkstra,
     .store = ExplicitStore::graph,
     .objectives = {O::minmax, O::coop},
     .fastest = true,
     .takes_domain = true,
     .needs_game = true,
     .iterations = nullptr,
     .summary = "Dijkstra from the accepting states on the materialized product",
     .solve = solve_explicit_dijkstra},
    {.name = "symbolic-vi",
     .engine = Engine::symbolic,
     .algorithm = A::vi,
     .objectives = {O::minmax, O::coop, O::qual},
     .is_default = true,
     .default_domain = ProductDomain::full,
     .takes_domain = true,
     .iterations = "value-iteration rounds on decision diagrams (on the full product: the "
                   "reference's count)",
     .summary = "value iteration on ADDs over the encoded game x DFA",
     .solve = solve_symbolic_vi},
    {.name = "symbolic-cost-layered",
     .engine = Engine::symbolic,
     .algorithm = A::cost_layered,
     .objectives = {O::minmax, O::coop, O::qual},
     .takes_domain = true,
     .iterations = "cost layers expanded (one per distinct value up to the initial state's)",
     .summary = "BDD layers by cost (a symbolic Dijkstra)",
     .solve = solve_symbolic_cost_layered},
    {.name = "regret-vi",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::graph,
     .objectives = {O::regret},
     .needs_game = true,
     .takes_budget = true,
     .iterations = "minmax, coop and regret value-iteration rounds on the game, G^u and G^br "
                   "(the reference's counts)",
     .summary = "the reference pipeline: G^u, G^br and value iteration on each (the oracle)",
     .solve = solve_regret_vi},
    // The regret default on the explicit engine: the oracle's values, far faster.
    {.name = "regret-fast",
     .engine = Engine::explicit_state,
     .algorithm = A::fast,
     .store = ExplicitStore::graph,
     .objectives = {O::regret},
     .is_default = true,
     .fastest = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = nullptr,
     .summary = "regret-bounded Dijkstra on the product, no G^u / G^br (quasar's own)",
     .solve = solve_regret_fast_row},
    {.name = "regret-symbolic",
     .engine = Engine::symbolic,
     .algorithm = A::vi,
     .objectives = {O::regret},
     .is_default = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = "minmax, coop and regret value-iteration rounds on decision diagrams (the "
                   "reference's counts)",
     .summary = "the reference pipeline on decision diagrams",
     .solve = solve_regret_symbolic_row},
    {.name = "admissible",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::graph,
     .objectives = {O::admissible, O::admissible_winning, O::best_effort},
     .is_default = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = nullptr,
     .summary = "permissive strategies on the reachable product as a turn-based game with a "
                "budget",
     .solve = solve_admissible_row},
    {.name = "admissible-symbolic",
     .engine = Engine::symbolic,
     .algorithm = A::cost_layered,
     .objectives = {O::admissible, O::admissible_winning, O::best_effort},
     .is_default = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = "cost layers of the min-max and the cooperative sweep",
     .summary = "min-max and cooperative values on BDD cost layers, the permissive strategy "
                "extracted on the reachable product",
     .solve = solve_admissible_symbolic_row},
    // The stochastic human's objectives (synth/stochastic.hpp): one row each, since only
    // probability takes a budget.
    {.name = "stochastic-expected",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::graph,
     .objectives = {O::expected},
     .is_default = true,
     .needs_game = true,
     .iterations = "exact policy evaluations (strict-improvement policy iteration)",
     .summary = "almost-sure region, float value iteration proposes, exact policy iteration "
                "certifies (rationals, precision 0)",
     .solve = solve_stochastic_expected},
    {.name = "stochastic-budget",
     .engine = Engine::explicit_state,
     .algorithm = A::vi,
     .store = ExplicitStore::graph,
     .objectives = {O::probability},
     .is_default = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = nullptr,
     .summary = "exact backward recursion over (state, energy spent) (rationals, precision 0)",
     .solve = solve_stochastic_budget},
    {.name = "stochastic-symbolic-expected",
     .engine = Engine::symbolic,
     .algorithm = A::vi,
     .objectives = {O::expected},
     .is_default = true,
     .needs_game = true,
     .iterations = "exact policy evaluations after the ADD policy (1: it was optimal)",
     .summary = "almost-sure region on BDDs, fixed-point value iteration on ADDs proposes the "
                "policy, exact policy iteration certifies (precision 0)",
     .solve = solve_stochastic_symbolic_expected},
    {.name = "stochastic-symbolic-budget",
     .engine = Engine::symbolic,
     .algorithm = A::vi,
     .objectives = {O::probability},
     .is_default = true,
     .needs_game = true,
     .takes_budget = true,
     .iterations = nullptr,
     .summary = "ADD recursion over the energy spent (a lower bound), exact backward recursion "
                "certifies (precision 0)",
     .solve = solve_stochastic_symbolic_budget},
}};

bool fits(const SolverRow& r, Objective o, Engine e) {
  return r.engine == e && r.objectives.contains(o);
}

/// "a, b and c".
std::string and_list(const std::vector<std::string>& items, const char* last = " and ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? last : ", ") + items[i];
  return out;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x == s) return;
  v.push_back(s);
}

[[noreturn]] void no_algorithm(const SolverRequest& q) {
  const std::string alg = settings::name(*q.algorithm);
  std::vector<std::string> engines, objectives, here;
  for (const auto& r : kRows) {
    if (r.algorithm == *q.algorithm) {
      add_unique(engines, settings::name(r.engine));
      for (const auto& e : settings::Table<Objective>::entries)
        if (r.objectives.contains(e.value)) add_unique(objectives, e.name);
    }
    if (fits(r, q.objective, q.engine)) add_unique(here, settings::name(r.algorithm));
  }
  std::string msg = "the " + alg + " algorithm ";
  bool on_engine = false;
  for (const auto& r : kRows) on_engine |= r.algorithm == *q.algorithm && r.engine == q.engine;
  if (!on_engine)
    msg += "runs on the " + and_list(engines, " or ") + " engine only";
  else
    msg += "solves " + and_list(objectives) + " only";
  msg += " (--objective " + std::string(settings::name(q.objective)) + " on the " +
         settings::name(q.engine) + " engine: --algorithm " + and_list(here, " or ") + ")";
  throw Error(ErrorKind::usage, msg);
}

[[noreturn]] void no_store(const SolverRequest& q) {
  const std::string store = settings::name(*q.store);
  std::vector<std::string> objectives, algorithms;
  for (const auto& r : kRows) {
    if (r.store != q.store) continue;
    for (const auto& e : settings::Table<Objective>::entries)
      if (r.objectives.contains(e.value)) add_unique(objectives, e.name);
    if (r.objectives.contains(q.objective)) add_unique(algorithms, settings::name(r.algorithm));
  }
  if (algorithms.empty())
    throw Error(ErrorKind::usage,
                "the " + store + " explicit store solves " + and_list(objectives) + " only");
  const std::string named = q.algorithm ? settings::name(*q.algorithm) : "this algorithm";
  throw Error(ErrorKind::usage, "the " + store + " explicit store runs " +
                                    and_list(algorithms, " or ") + " only (--algorithm " + named +
                                    " needs another store)");
}

}  // namespace

std::span<const SolverRow> solver_rows() {
  return kRows;
}

SolverChoice choose_solver(const SolverRequest& q) {
  bool any = false;
  std::vector<std::string> engines;
  for (const auto& r : kRows) {
    any |= fits(r, q.objective, q.engine);
    if (r.objectives.contains(q.objective)) add_unique(engines, settings::name(r.engine));
  }
  if (!any)
    throw Error(ErrorKind::usage, "--objective " + std::string(settings::name(q.objective)) +
                                      " runs on the " + and_list(engines, " or ") + " engine only");
  if (q.store && q.engine == Engine::symbolic)
    throw Error(ErrorKind::usage, "--explicit-store applies to the explicit engine only");
  const SolverRow* pick = nullptr;
  bool algorithm_fits = false;
  for (const auto& r : kRows) {
    if (!fits(r, q.objective, q.engine)) continue;
    if (q.algorithm && r.algorithm != *q.algorithm) continue;
    algorithm_fits = true;
    if (q.store && r.store != q.store) continue;
    // Without an algorithm or a store named, the engine's default for the objective.
    if (!pick || (!q.algorithm && !q.store && r.is_default && !pick->is_default)) pick = &r;
  }
  if (!algorithm_fits) no_algorithm(q);
  if (!pick) no_store(q);
  SolverChoice c;
  c.row = pick;
  c.domain = pick->default_domain;
  if (q.domain) {
    if (pick->takes_domain)
      c.domain = *q.domain;
    else
      c.notes.push_back("--product " + std::string(settings::name(*q.domain)) +
                        " is ignored: the " + pick->name + " solver has its own product");
  }
  return c;
}

SolveOutput solve(const SolverChoice& choice, const SolveInput& input,
                  const SolveSettings& settings) {
  if (!choice.row) throw Error(ErrorKind::internal, "synth::solve: no solver chosen");
  if (choice.row->needs_game && !input.game)
    throw Error(ErrorKind::internal,
                std::string("synth::solve: the ") + choice.row->name + " solver needs the game");
  SolveOutput out;
  SolveSettings s = settings;
  s.domain = choice.domain;
  choice.row->solve(input, s, out);
  return out;
}

Algorithm default_algorithm(Objective objective, Engine engine) {
  const SolverRow* pick = nullptr;
  for (const auto& r : kRows)
    if (fits(r, objective, engine) && (!pick || (r.is_default && !pick->is_default))) pick = &r;
  return pick ? pick->algorithm : Algorithm::vi;
}

std::optional<Algorithm> settle_algorithm(Objective objective, Engine engine, Algorithm alg) {
  bool was_fastest = false;
  for (const auto& r : kRows) {
    if (fits(r, objective, engine) && r.algorithm == alg) return std::nullopt;
    was_fastest |= r.algorithm == alg && r.fastest;
  }
  if (was_fastest)
    for (const auto& r : kRows)
      if (fits(r, objective, engine) && r.fastest) return r.algorithm;
  return default_algorithm(objective, engine);
}

bool takes_budget(Objective objective) {
  for (const auto& r : kRows)
    if (r.takes_budget && r.objectives.contains(objective)) return true;
  return false;
}

std::string budget_objectives_text() {
  std::vector<std::string> names;
  for (const auto& e : settings::Table<Objective>::entries)
    if (takes_budget(e.value)) names.push_back(e.name);
  return and_list(names, " or ");
}

BudgetChoice check_budget(Objective objective, const std::optional<std::int64_t>& budget,
                          const std::string& budget_name, const std::string& reg_factor) {
  check_budget_or_factor(budget.has_value(), !reg_factor.empty(), "--budget", "--reg-factor");
  if (!takes_budget(objective) && (budget || !reg_factor.empty()))
    throw Error(ErrorKind::usage,
                "--budget / --reg-factor need --objective " + budget_objectives_text());
  BudgetChoice c;
  c.budget = budget;
  c.budget_name = budget_name;
  if (budget && *budget < 0)
    throw Error(ErrorKind::usage, "--budget " + std::to_string(*budget) + " is negative");
  if (!reg_factor.empty()) c.factor = parse_reg_factor(reg_factor);
  return c;
}

std::int64_t admissible_budget(const game::TurnGame& game, const BudgetChoice& choice) {
  if (choice.budget) return admissible_budget(std::nullopt, choice);
  return admissible_budget(min_budget(game), choice);
}

std::int64_t admissible_budget(std::optional<std::int64_t> min, const BudgetChoice& choice) {
  if (choice.budget) {
    if (*choice.budget < 0)
      throw Error(ErrorKind::usage, "--budget " + std::to_string(*choice.budget) + " is negative");
    return *choice.budget;
  }
  if (!min)
    throw Error(ErrorKind::usage,
                "the robot cannot always finish (no min budget), so --reg-factor has nothing to "
                "scale: give --budget B");
  BudgetChoice factor_only;
  factor_only.factor = choice.factor;
  return resolve_budget(*min, factor_only);
}

AdmissibleObjective admissible_objective(Objective o) {
  switch (o) {
    case Objective::admissible:
      return AdmissibleObjective::admissible;
    case Objective::admissible_winning:
      return AdmissibleObjective::admissible_winning;
    case Objective::best_effort:
      return AdmissibleObjective::best_effort;
    default:
      throw Error(ErrorKind::internal, "admissible_objective: not an admissible objective");
  }
}

}  // namespace quasar::synth
