// The façade (see quasar.hpp): maps its plain types onto io::Scenario and io::run_pipeline.
#include "quasar/quasar.hpp"

#include <algorithm>

#include "common/limits.hpp"
#include "game/arena.hpp"
#include "io/analyze.hpp"
#include "io/explain.hpp"
#include "io/pipeline.hpp"
#include "io/play_record.hpp"
#include "io/prism.hpp"
#include "io/report.hpp"
#include "io/scenario.hpp"
#include "io/strategy_writer.hpp"
#include "ltlf/parser.hpp"
#include "ltlf/translate.hpp"
#include "ltlf/writers.hpp"
#include "play/counter.hpp"
#include "play/rollout.hpp"
#include "synth/regret.hpp"

#ifndef QUASAR_VERSION
#define QUASAR_VERSION "unknown"
#endif

namespace quasar {

struct Result::State {
  std::unique_ptr<io::RunResult> run;
  game::AliasTable aliases;
};

namespace {

std::optional<std::int64_t> finite(dd::Value v) {
  if (v == dd::kInf) return std::nullopt;
  return v;
}

io::Scenario make_scenario(const Problem& p, const SolveOptions& o) {
  io::Scenario sc;
  if (!p.scenario.empty()) sc = io::load_scenario(p.scenario);
  if (!p.domain.empty()) sc.domain = p.domain;
  if (!p.problem.empty()) sc.problem = p.problem;
  if (!p.task.empty()) sc.task = p.task;
  if (sc.problem.empty() || sc.task.empty())
    throw Error(ErrorKind::usage, "need a scenario file or a problem and a task");
  for (const auto& [k, v] : p.aliases) sc.aliases[k] = v;
  if (p.alias_pij) sc.alias_pij = *p.alias_pij;
  for (const auto& f : p.facts) sc.facts.push_back(f);
  for (const auto& [k, v] : p.set) sc.set[k] = v;
  if (p.weight) sc.weight = *p.weight;
  if (!p.turns.empty()) sc.turns = p.turns;
  if (p.human_bound) sc.human_bound = *p.human_bound;
  if (!p.human_prefixes.empty() || !p.human_actions.empty()) {
    sc.human_prefixes = p.human_prefixes;
    sc.human_names = p.human_actions;
  }
  if (p.unit_costs) sc.unit_costs = *p.unit_costs;
  if (!o.objective.empty()) sc.objective = io::parse_objective(o.objective);
  if (!o.engine.empty()) sc.engine = io::parse_engine(o.engine);
  if (!o.tr.empty()) sc.tr = io::parse_tr(o.tr);
  if (!o.algorithm.empty()) sc.algorithm = io::parse_algorithm(o.algorithm);
  // A changed engine or objective without an algorithm: as the CLI (the registry decides).
  if ((!o.engine.empty() || !o.objective.empty()) && o.algorithm.empty()) io::settle_algorithm(sc);
  if (!o.product.empty()) {
    if (o.product != "full" && o.product != "reachable")
      throw Error(ErrorKind::usage, "product must be full or reachable, not '" + o.product + "'");
    sc.product = settings::parse<settings::ProductDomain>(o.product);
  }
  if (!o.ltlf_backend.empty()) sc.ltlf_backend = o.ltlf_backend;
  synth::check_budget_or_factor(o.budget.has_value(), !o.reg_factor.empty(), "a budget",
                                "a reg_factor");
  if (o.budget) {
    if (*o.budget < 0 || *o.budget > io::kMaxBudget)
      throw Error(ErrorKind::usage, "budget must be an integer from 0 to " +
                                        std::to_string(io::kMaxBudget) + " (got " +
                                        std::to_string(*o.budget) + ")");
    sc.budget = o.budget;
    sc.budget_name = "budget";
    sc.reg_factor.clear();
  }
  if (!o.reg_factor.empty()) {
    sc.reg_factor = o.reg_factor;
    sc.budget.reset();
  }
  // The domain default depends on the turn model, so it is settled last (as in the CLI).
  if (sc.domain.empty()) sc.domain = io::default_domain(sc.turns);
  return sc;
}

/// Game-state variable values of a state given by its true atoms.
std::vector<std::uint32_t> state_of(const Result::State& st, const std::vector<std::string>& atoms,
                                    std::optional<std::uint32_t> k) {
  const io::RunResult& r = *st.run;
  const pddl::Task& task = r.arena.task;
  std::vector<std::int64_t> val(task.variables.size(), -1);
  for (const auto& a : atoms) {
    const game::Proposition p = game::resolve_proposition(task, a, st.aliases);
    if (val[p.var] >= 0 && val[p.var] != std::int64_t(p.value))
      throw Error(ErrorKind::usage, "state lists two values of variable " +
                                        task.variables[p.var].name + " (one is '" + a + "')");
    val[p.var] = p.value;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t v = 0; v < val.size(); ++v) {
    if (val[v] < 0) {
      const auto& atom = task.variables[v].atom;
      const auto none = std::find(atom.begin(), atom.end(), -1);
      if (none == atom.end())
        throw Error(ErrorKind::usage, "state gives no atom of variable " + task.variables[v].name +
                                          " (one of its values must hold)");
      val[v] = none - atom.begin();
    }
    out.push_back(std::uint32_t(val[v]));
  }
  if (r.arena.human_bound) {
    const std::uint32_t kk = k.value_or(*r.arena.human_bound);
    if (kk > *r.arena.human_bound)
      throw Error(ErrorKind::usage, "k = " + std::to_string(kk) + " exceeds the human bound " +
                                        std::to_string(*r.arena.human_bound));
    out.push_back(kk);
  } else if (k) {
    throw Error(ErrorKind::usage, "k is only meaningful with a human bound");
  }
  return out;
}

std::uint32_t dfa_or_initial(const io::RunResult& r, std::optional<std::uint32_t> dfa) {
  const std::uint32_t z = dfa.value_or(r.dfa_view.initial);
  if (z >= r.dfa_view.num_states)
    throw Error(ErrorKind::usage, "DFA state " + std::to_string(z) + " out of range (the DFA has " +
                                      std::to_string(r.dfa_view.num_states) + " states)");
  return z;
}

std::vector<std::string> strings(const nlohmann::json& a) {
  std::vector<std::string> out;
  for (const auto& x : a) out.push_back(x.get<std::string>());
  return out;
}

std::optional<std::uint32_t> k_of(const io::RunResult& r, std::uint32_t game_state) {
  if (!r.arena.human_bound) return std::nullopt;
  return r.game->values(game_state).back();
}

dd::Value b_value(const std::optional<std::int64_t>& b) {
  return b ? *b : dd::kInf;
}

std::optional<RegretMemory> memory_of(dd::Value u, dd::Value b) {
  return RegretMemory{u, finite(b)};
}

/// The memory a query runs with: the given one (regret only) or the initial one.
RegretMemory query_memory(const io::RunResult& r, const std::optional<RegretMemory>& m) {
  if (r.admissible)
    throw Error(ErrorKind::usage,
                "an admissible strategy is queried along a play (its positions carry memory): "
                "use strategy() or rollout()");
  if (!r.regret && m) throw Error(ErrorKind::usage, "only regret strategies have memory (u, b)");
  return m.value_or(RegretMemory{});
}

/// Fills a StrategyState from an outcome node.
StrategyState strategy_state(const io::RunResult& r, const play::Outcome::Node& n) {
  const std::uint32_t game_state = n.position.game_state, dfa_state = n.position.dfa_state;
  StrategyState s;
  s.atoms = strings(io::atoms_json(r.arena, *r.game, game_state));
  s.k = k_of(r, game_state);
  s.dfa = dfa_state;
  s.accepting = n.accepting;
  s.value = finite(n.value);
  if (n.choice >= 0)
    s.action = play::format_op(r.arena, r.game->graph.choice_op[std::size_t(n.choice)]);
  for (std::uint32_t op : n.allowed) s.optimal.push_back(play::format_op(r.arena, op));
  if (r.regret) s.memory = memory_of(n.position.memory.word[0], n.position.memory.word[1]);
  return s;
}

void add_successors(const io::RunResult& r, const play::Outcome& out,
                    std::vector<StrategyState>& states) {
  for (const auto& e : out.edges)
    states[e.from].successors.push_back({play::format_op(r.arena, e.human_op), e.to});
}

}  // namespace

std::string version() {
  return QUASAR_VERSION;
}

Result solve(const Problem& problem, const SolveOptions& options) {
  const io::Scenario sc = make_scenario(problem, options);
  io::RunOptions ro;
  // 0 = none; anything else is read as every subcommand reads --timeout.
  if (options.timeout_s != 0)
    ro.deadline = Deadline::after_seconds(checked_timeout(options.timeout_s, "timeout"));
  ro.node_limit = options.node_limit;
  ro.verify = options.verify;
  ro.need_explicit_game = true;  // strategy queries and rollouts read the game graph
  ro.progress = options.progress;
  ro.count_graphs = options.count_graphs;
  auto st = std::make_shared<Result::State>();
  st->run = io::run_pipeline(sc, ro);
  st->aliases = io::scenario_aliases(sc, st->run->arena.task);
  if (st->run->check && !st->run->check->ok)
    throw Error(ErrorKind::internal, "strategy verification failed: " + st->run->check->message);
  if (st->run->regret_check && !st->run->regret_check->ok)
    throw Error(ErrorKind::internal,
                "regret strategy verification failed: " + st->run->regret_check->message);
  Result r;
  r.state_ = std::move(st);
  return r;
}

std::string analyze_json(const Problem& problem, const SolveOptions& options,
                         std::uint32_t max_human_bound) {
  const io::Scenario sc = make_scenario(problem, options);
  if (options.timeout_s < 0) throw Error(ErrorKind::usage, "timeout must not be negative");
  io::AnalyzeOptions ao;
  ao.max_human_bound = max_human_bound;
  if (options.timeout_s > 0) ao.deadline = Deadline::after_seconds(options.timeout_s);
  return io::analysis_json(io::analyze(sc, ao)).dump();
}

std::string Result::objective() const {
  return io::to_string(state_->run->scenario.objective);
}

bool Result::winning() const {
  return state_->run->winning();
}

std::optional<std::int64_t> Result::value() const {
  const io::RunResult& r = *state_->run;
  if (r.admissible) return r.admissible->value;
  return finite(r.regret ? r.regret->report().regret : r.solution->initial_value());
}

std::uint32_t Result::iterations() const {
  const io::RunResult& r = *state_->run;
  if (r.admissible) return std::uint32_t(r.admissible->iterations_adversarial);
  return r.regret ? r.regret->report().iterations.regret.value_or(0) : r.solution->iterations();
}

std::string Result::json() const {
  return io::result_json(*state_->run).dump();
}

namespace {

/// A state query resolved: game-state values, DFA state, regret memory.
struct Query {
  std::vector<std::uint32_t> vals;
  std::uint32_t dfa = 0;
  RegretMemory memory;
};

Query make_query(const Result::State& st, const std::vector<std::string>& atoms,
                 std::optional<std::uint32_t> dfa, std::optional<std::uint32_t> k,
                 const std::optional<RegretMemory>& memory) {
  const io::RunResult& r = *st.run;
  Query q;
  q.memory = query_memory(r, memory);
  q.vals = state_of(st, atoms, k);
  q.dfa = dfa_or_initial(r, dfa);
  return q;
}

}  // namespace

std::vector<std::string> Result::optimal_actions(const std::vector<std::string>& atoms,
                                                 std::optional<std::uint32_t> dfa,
                                                 std::optional<std::uint32_t> k,
                                                 std::optional<RegretMemory> memory) const {
  const io::RunResult& r = *state_->run;
  const Query q = make_query(*state_, atoms, dfa, k, memory);
  const std::vector<std::uint32_t> ops =
      r.regret ? r.regret->optimal_ops(q.vals, q.dfa, q.memory.u, b_value(q.memory.b))
               : r.solution->optimal_ops(q.vals, q.dfa);
  std::vector<std::string> out;
  for (std::uint32_t op : ops) out.push_back(play::format_op(r.arena, op));
  return out;
}

std::optional<std::int64_t> Result::value_at(const std::vector<std::string>& atoms,
                                             std::optional<std::uint32_t> dfa,
                                             std::optional<std::uint32_t> k,
                                             std::optional<RegretMemory> memory) const {
  const io::RunResult& r = *state_->run;
  const Query q = make_query(*state_, atoms, dfa, k, memory);
  return finite(r.regret ? r.regret->value(q.vals, q.dfa, q.memory.u, b_value(q.memory.b))
                         : r.solution->value(q.vals, q.dfa));
}

std::uint32_t Result::dfa_initial() const {
  return state_->run->dfa_view.initial;
}

std::uint32_t Result::dfa_step(std::uint32_t from, const std::vector<std::string>& atoms) const {
  const io::RunResult& r = *state_->run;
  const auto vals = state_of(*state_, atoms, std::nullopt);
  const auto& props = r.dfa_view.props;
  std::unique_ptr<bool[]> label(new bool[props.size() + 1]);
  for (std::size_t i = 0; i < props.size(); ++i) label[i] = game::holds(props[i], vals);
  return r.dfa_view.step(dfa_or_initial(r, from), std::span<const bool>(label.get(), props.size()));
}

std::vector<StrategyState> Result::strategy(std::size_t max_states) const {
  const io::RunResult& r = *state_->run;
  const auto strategy = io::run_strategy(r);
  const play::Outcome out = play::strategy_outcome(*strategy, max_states);
  std::vector<StrategyState> states;
  for (const auto& n : out.nodes) states.push_back(strategy_state(r, n));
  add_successors(r, out, states);
  return states;
}

std::string Result::strategy_json() const {
  const io::RunResult& r = *state_->run;
  if (!r.regret && !r.admissible && !r.winning()) {
    const play::CounterStrategy cs = play::counter_strategy(*r.game, r.dfa_view, *r.solution);
    io::ExplainOptions eo;
    eo.conjuncts = false;
    return io::counter_strategy_file_json(*state_->run, cs, io::explain_lost_game(*state_->run, eo))
        .dump();
  }
  const auto strategy = io::run_strategy(r);
  const play::Outcome out = play::strategy_outcome(*strategy);
  return io::strategy_json(r.arena, *r.game, out, *strategy).dump();
}

std::string Result::explanation_json(bool conjuncts) const {
  io::RunResult& r = *state_->run;  // has its explicit game: explaining adds nothing to it
  if (r.winning()) return "";
  io::ExplainOptions eo;
  eo.conjuncts = conjuncts;
  return io::explanation_json(r, io::explain_lost_game(r, eo)).dump();
}

Rollout Result::rollout(const std::string& policy, std::uint64_t seed, std::uint32_t max_steps,
                        double epsilon) const {
  const io::RunResult& r = *state_->run;
  const play::HumanPolicy p = play::parse_policy(policy);
  const play::Play ro = play::autoplay(*io::run_strategy(r), p, seed, max_steps, epsilon);
  Rollout out;
  out.policy = play::to_string(p);
  for (const auto& s : ro.steps) {
    RolloutStep st;
    st.atoms = strings(io::atoms_json(r.arena, *r.game, s.before.game_state));
    st.k = k_of(r, s.before.game_state);
    st.dfa = s.before.dfa_state;
    st.value = finite(s.value_before);
    st.robot = play::format_op(r.arena, s.robot_op);
    st.human = play::format_op(r.arena, s.human_op);
    if (ro.regret) st.memory = memory_of(s.before.memory.word[0], s.before.memory.word[1]);
    st.cost = s.cost;
    st.cost_so_far = s.cost_so_far;
    out.steps.push_back(std::move(st));
  }
  out.final_atoms = strings(io::atoms_json(r.arena, *r.game, ro.current().game_state));
  out.reached = ro.finished;
  out.end = ro.end;
  if (ro.regret) out.regret = finite(ro.play_regret().value_or(dd::kInf));
  out.total_cost = ro.total_cost();
  return out;
}

std::string Result::rollout_json(const std::string& policy, std::uint64_t seed,
                                 std::uint32_t max_steps, double epsilon) const {
  const io::RunResult& r = *state_->run;
  const play::HumanPolicy p = play::parse_policy(policy);
  const play::Play ro = play::autoplay(*io::run_strategy(r), p, seed, max_steps, epsilon);
  return io::rollout_json(r.arena, *r.game, ro, p, seed).dump();
}

std::string Result::simulation_json(std::uint64_t runs, std::uint64_t seed, std::uint32_t max_steps,
                                    double epsilon) const {
  const io::RunResult& r = *state_->run;
  if (runs == 0) throw Error(ErrorKind::usage, "simulate: runs must be at least 1");
  const auto strategy = io::run_strategy(r);
  std::vector<play::SimulationStats> stats;
  for (const auto h : {play::HumanPolicy::adversarial, play::HumanPolicy::cooperative,
                       play::HumanPolicy::random, play::HumanPolicy::epsilon_greedy})
    stats.push_back(play::simulate(*strategy, h, runs, seed, max_steps, epsilon));
  return io::simulation_json(stats, seed, epsilon).dump();
}

std::string Result::play_json(const std::string& policy, std::uint64_t seed,
                              std::uint32_t max_steps) const {
  return io::autoplay_json(*state_->run, play::parse_policy(policy), seed, max_steps).dump(1);
}

std::string Result::play_html(const std::string& policy, std::uint64_t seed,
                              std::uint32_t max_steps) const {
  return io::play_html(
      io::autoplay_json(*state_->run, play::parse_policy(policy), seed, max_steps));
}

std::string Result::prism_model() const {
  return io::prism_model(*state_->run);
}

std::vector<std::string> Result::warnings() const {
  std::vector<std::string> w = io::world_warnings(state_->run->arena);
  w.insert(w.end(), state_->run->notes.begin(), state_->run->notes.end());
  return w;
}

Dfa dfa(const std::string& formula, const std::string& backend, double timeout_s) {
  dd::Options mo;  // a DFA's guards are small: skip the default big tables
  mo.initial_nodes = std::size_t{1} << 12;
  mo.cache_entries = std::size_t{1} << 14;
  dd::Manager mgr(mo);
  ltlf::TranslateOptions opt;
  opt.backend = ltlf::parse_backend(backend);
  if (timeout_s != 0) opt.deadline = Deadline::after_seconds(checked_timeout(timeout_s, "timeout"));
  ltlf::FormulaStore store;
  ltlf::ParseOptions po;
  po.source_name = "<formula>";  // as `quasar dfa`
  const ltlf::Formula f = ltlf::parse(store, formula, po);
  const ltlf::Dfa d = ltlf::translate(store, f, mgr, opt);
  const std::string printed = store.to_string(f);
  Dfa out;
  out.propositions = d.propositions();
  out.num_states = d.num_states();
  out.initial = d.initial();
  for (std::uint32_t s = 0; s < d.num_states(); ++s) {
    out.accepting.push_back(d.accepting(s));
    for (const auto& e : d.edges(s))
      out.edges.push_back({s, e.target, ltlf::guard_to_string(d, e.guard, false)});
  }
  out.hoa = ltlf::to_hoa(d, printed);
  out.dot = ltlf::to_dot(d, printed);
  out.dot_ltlf2dfa = ltlf::to_dot_ltlf2dfa(d);
  return out;
}

}  // namespace quasar
