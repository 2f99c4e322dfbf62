// The scenario pipeline (see pipeline.hpp).
#include "io/pipeline.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>

#include "common/bits.hpp"
#include "common/checked.hpp"
#include "common/error.hpp"
#include "game/load.hpp"
#include "io/game_file.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"
#include "synth/compact.hpp"
#include "synth/explicit.hpp"
#include "synth/full_product.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::io {
namespace {

class Timer {
 public:
  Timer(RunResult& r, std::string name, Progress* p) : r_(r), name_(std::move(name)) {
    if (p) p->phase(name_);
    start_ = std::chrono::steady_clock::now();
  }
  ~Timer() {
    const std::chrono::duration<double> d = std::chrono::steady_clock::now() - start_;
    r_.times.emplace_back(name_, d.count());
  }

 private:
  RunResult& r_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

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
  for (const auto& [object, label] : sc.labels) {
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
  game::LoadOptions lo;
  if (sc.weight) {
    if (!valid_weight(*sc.weight))
      throw Error(ErrorKind::usage, "the weighting factor must be an integer in [1, 2^53]");
    lo.weight = *sc.weight;
  }
  lo.numeric = sc.set;
  lo.facts = sc.facts;
  lo.arena.human.prefixes = sc.human_prefixes;
  lo.arena.human.names = sc.human_names;
  lo.arena.turns = game::parse_turn_model(sc.turns);
  lo.arena.human_bound = sc.human_bound;
  lo.arena.unit_costs = sc.unit_costs;
  lo.translate.deadline = deadline;
  game::Arena arena = game::load_arena(sc.domain, sc.problem, lo);
  check_labels(sc, arena.task);
  return arena;
}

namespace {

/// Admissible objectives: the reachable product as a turn-based game, solved within the
/// scenario's budget (or ceil(reg_factor x min budget)).
void solve_admissible_run(RunResult& r, const game::ExploreOptions& eo, const RunOptions& opt) {
  {
    Timer t(r, "product", nullptr);
    r.product = std::make_shared<game::ProductGame>(game::build_product(*r.game, r.dfa_view, eo));
    r.turn_game = std::make_shared<game::TurnGame>(game::product_turn_game(*r.product));
  }
  Timer t(r, "solve", opt.progress);
  GameSolveOptions go;
  go.budget = r.scenario.budget;
  go.reg_factor = r.scenario.reg_factor;
  synth::AdmissibleOptions ao;
  ao.objective = admissible_objective(r.scenario.objective);
  ao.budget = game_budget(*r.turn_game, go);
  ao.count_unrolled = opt.count_graphs;
  ao.deadline = opt.deadline;
  r.admissible = synth::solve_admissible(*r.turn_game, ao);
}

}  // namespace

std::unique_ptr<RunResult> run_pipeline(const Scenario& sc, const RunOptions& opt) {
  auto r = std::make_unique<RunResult>();
  r->scenario = sc;
  const bool symbolic = sc.engine == synth::Engine::symbolic;
  if (sc.algorithm == Algorithm::cost_layered && !symbolic)
    throw Error(ErrorKind::usage, "the cost-layered algorithm needs --engine symbolic");
  if (sc.algorithm == Algorithm::dijkstra && symbolic)
    throw Error(ErrorKind::usage, "the dijkstra algorithm is explicit only");
  if (sc.algorithm == Algorithm::dijkstra && sc.objective == synth::Objective::qual)
    throw Error(ErrorKind::usage, "the dijkstra algorithm solves minmax and coop games only");
  const bool regret = sc.objective == synth::Objective::regret;
  if (regret && (sc.algorithm == Algorithm::dijkstra || sc.algorithm == Algorithm::cost_layered))
    throw Error(ErrorKind::usage,
                "the regret objective's algorithms are vi (the reference "
                "pipeline) and fast (explicit)");
  if (sc.algorithm == Algorithm::fast && !regret)
    throw Error(ErrorKind::usage, "the fast algorithm is the regret objective's");
  if (sc.algorithm == Algorithm::fast && symbolic)
    throw Error(ErrorKind::usage, "the fast regret algorithm is explicit only");
  if (sc.budget && !sc.reg_factor.empty())
    throw Error(ErrorKind::usage, "give --budget or --reg-factor, not both");
  const bool admissible = settings::is_admissible(sc.objective);
  if (admissible && symbolic)
    throw Error(ErrorKind::usage, "--objective " + std::string(settings::name(sc.objective)) +
                                      " runs on the explicit engine only");
  if (!regret && !admissible && (sc.budget || !sc.reg_factor.empty()))
    throw Error(ErrorKind::usage,
                "--budget / --reg-factor need --objective regret, admissible, "
                "admissible-winning or best-effort");
  synth::RegretOptions rgo;
  if (regret) {
    // Budget options are checked before any work is done.
    rgo.budget.budget = sc.budget;
    rgo.budget.budget_name = sc.budget_name;
    if (sc.budget && *sc.budget < 0)
      throw Error(ErrorKind::usage, "--budget " + std::to_string(*sc.budget) + " is negative");
    if (!sc.reg_factor.empty()) rgo.budget.factor = synth::parse_reg_factor(sc.reg_factor);
  }
  if (!sc.explicit_store.empty() && symbolic)
    throw Error(ErrorKind::usage, "--explicit-store applies to the explicit engine only");
  if (sc.explicit_store == "compact" && sc.algorithm == Algorithm::dijkstra)
    throw Error(ErrorKind::usage,
                "the compact explicit store runs value iteration only (use --explicit-store "
                "graph with dijkstra)");
  // The compact store is the explicit engine's default for value iteration.
  const bool compact_objective = sc.objective == synth::Objective::minmax ||
                                 sc.objective == synth::Objective::coop ||
                                 sc.objective == synth::Objective::qual;
  if (sc.explicit_store == "compact" && !compact_objective)
    throw Error(ErrorKind::usage, "the compact explicit store solves minmax, coop and qual only");
  const bool compact = !symbolic && sc.algorithm == Algorithm::vi && sc.explicit_store != "graph" &&
                       compact_objective;

  {
    Timer t(*r, "translate", opt.progress);
    r->arena = load_world(sc, opt.deadline);
  }
  opt.deadline.check("translation");
  {
    Timer t(*r, "dfa", opt.progress);
    dd::Options mo;
    mo.node_limit = opt.node_limit;
    r->manager = std::make_unique<dd::Manager>(mo);
    ltlf::TranslateOptions lo;
    lo.backend = ltlf::parse_backend(sc.ltlf_backend);
    lo.empty_trace = ltlf::parse_empty_trace(sc.empty_trace);
    lo.deadline = opt.deadline;
    // Syntax errors name the task (positions are within the formula text).
    ltlf::FormulaStore store;
    ltlf::ParseOptions po;
    po.source_name = "<task>";
    r->dfa = ltlf::translate(store, ltlf::parse(store, sc.task, po), *r->manager, lo);
    const game::AliasTable aliases = scenario_aliases(sc, r->arena.task);
    // Well-formed atoms that no reachable state has (or static ones) are constants: the
    // task is solved with them fixed, and the result says so.
    std::vector<std::pair<std::size_t, bool>> fixed;
    const auto& props = r->dfa.propositions();
    for (std::size_t i = 0; i < props.size(); ++i) {
      bool resolves = true;
      try {
        game::resolve_proposition(r->arena.task, props[i], aliases);
      } catch (const Error& e) {
        if (e.kind() != ErrorKind::input) throw;
        resolves = false;
      }
      if (resolves) continue;
      const auto c = game::constant_proposition(r->arena.task, props[i], aliases);
      if (!c) continue;  // dfa_view reports it
      fixed.emplace_back(i, *c);
      r->constant_props.emplace_back(props[i], *c);
    }
    if (!fixed.empty()) r->dfa = ltlf::fix_propositions(r->dfa, fixed);
    r->dfa_view = game::dfa_view(r->dfa, r->arena.task, aliases);
  }
  const bool need_game =
      (!symbolic && !compact) || regret || admissible || opt.verify || opt.need_explicit_game;
  game::ExploreOptions eo;
  eo.deadline = opt.deadline;
  eo.progress = opt.progress;
  if (need_game) {
    Timer t(*r, "explore", nullptr);  // game::explore reports its own phase
    r->game = std::make_shared<game::ExplicitGame>(game::explore(r->arena, eo));
  }
  if (admissible) {
    solve_admissible_run(*r, eo, opt);
    return r;
  }
  if (regret) {
    Timer t(*r, "solve", opt.progress);
    rgo.engine = sc.engine;
    rgo.tr = sc.tr;
    rgo.algorithm = sc.algorithm == Algorithm::fast ? synth::RegretAlgorithm::fast
                                                    : synth::RegretAlgorithm::reference;
    rgo.count_graphs = opt.count_graphs;
    rgo.utility_zero_code = opt.utility_zero_code;
    rgo.deadline = opt.deadline;
    rgo.node_limit = opt.node_limit;
    rgo.progress = opt.progress;
    const synth::RegretInput in{r->arena, r->dfa, r->dfa_view, r->game};
    r->regret = symbolic ? synth::solve_regret_symbolic(in, rgo)
                : rgo.algorithm == synth::RegretAlgorithm::fast
                    ? synth::solve_regret_fast(in, rgo)
                    : synth::solve_regret_explicit(in, rgo);
  }
  if (regret) {
    std::uint64_t b = bits_for(r->dfa.num_states());
    for (std::uint32_t d : r->arena.state_domain_sizes()) b += bits_for(d);
    r->bool_vars = b;
    const synth::RegretReport& rep = r->regret->report();
    // The symbolic engine's own count includes the utility and best-alternative bits.
    if (rep.stats.bool_vars) r->bool_vars = *rep.stats.bool_vars;
    if (opt.verify && rep.min_budget != dd::kInf) {
      Timer t(*r, "verify", opt.progress);
      synth::RegretCheckOptions co;
      co.all_optimal = opt.all_optimal;
      co.deadline = opt.deadline;
      r->regret_check = synth::check_regret_strategy(synth::CheckGame{*r->game, r->dfa_view},
                                                     rep.budget, rep.regret, *r->regret, co);
    }
    return r;
  }
  // Which product states the engines iterate over: every (reachable game state, DFA state)
  // pair (the reference's §5.1 set, whose iteration counts the tests assert) by default for
  // value iteration; the reachable product for Dijkstra / cost-layered or when asked.
  const bool full = sc.product.empty() ? sc.algorithm == Algorithm::vi : sc.product == "full";
  if (compact) {
    {
      Timer t(*r, "explore (compact)", nullptr);  // build_compact_game reports its own phase
      r->compact = std::make_shared<game::CompactGame>(game::build_compact_game(r->arena, eo));
    }
    Timer t(*r, "solve", opt.progress);
    synth::CompactOptions co;
    co.full_product = full;
    co.deadline = opt.deadline;
    co.progress = opt.progress;
    r->solution = synth::solve_compact(r->compact, r->dfa_view, sc.objective, co);
  } else if (!symbolic) {
    {
      Timer t(*r, "product", full ? opt.progress : nullptr);  // build_product reports its own
      r->product = std::make_shared<game::ProductGame>(
          full ? synth::full_product(*r->game, r->dfa_view, opt.deadline)
               : game::build_product(*r->game, r->dfa_view, eo));
    }
    Timer t(*r, "solve", opt.progress);
    synth::ExplicitOptions xo;
    xo.algorithm = sc.algorithm == Algorithm::dijkstra ? synth::ExplicitAlgorithm::dijkstra
                                                       : synth::ExplicitAlgorithm::value_iteration;
    xo.deadline = opt.deadline;
    xo.progress = opt.progress;
    r->solution = synth::solve_explicit(r->game, r->product, sc.objective, xo);
  } else {
    Timer t(*r, "solve", opt.progress);
    synth::SymbolicOptions so;
    so.objective = sc.objective;
    so.tr = sc.tr;
    so.algorithm = sc.algorithm == Algorithm::cost_layered
                       ? synth::SymbolicAlgorithm::cost_layered
                       : synth::SymbolicAlgorithm::value_iteration;
    so.domain = full ? synth::ProductDomain::full : synth::ProductDomain::reachable;
    so.order = sc.state_order == "by-variable"   ? game::StateOrder::by_variable
               : sc.state_order == "interleaved" ? game::StateOrder::interleaved
                                                 : game::StateOrder::automatic;
    so.deadline = opt.deadline;
    so.node_limit = opt.node_limit;
    so.progress = opt.progress;
    r->solution = synth::solve_symbolic(r->arena, r->dfa, r->dfa_view.props, so);
    if (r->solution->initial_value() == kOverflowCost)
      throw value_overflow_error("symbolic engine");
  }
  const synth::EngineStats st = r->solution->engine_stats();
  if (st.bool_vars) {
    r->bool_vars = *st.bool_vars;
  } else {
    std::uint64_t b = bits_for(r->dfa.num_states());
    for (std::uint32_t d : r->arena.state_domain_sizes()) b += bits_for(d);
    r->bool_vars = b;
  }
  if (opt.verify) {
    Timer t(*r, "verify", opt.progress);
    synth::CheckOptions co;
    co.all_optimal = opt.all_optimal;
    co.deadline = opt.deadline;
    r->check = synth::check_solution(synth::CheckGame{*r->game, r->dfa_view}, *r->solution, co);
  }
  return r;
}

}  // namespace quasar::io
