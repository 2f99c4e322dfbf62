// JSON reports (see report.hpp).
#include "io/report.hpp"

#include "io/game_file.hpp"
#include "io/scenario.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

json value_or_null(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

/// atoms, k (bounded games only) and dfa of a product state, added to `out`.
void put_state(json& out, const game::Arena& arena, const game::ExplicitGame& game,
               const play::Position& ps) {
  out["atoms"] = atoms_json(arena, game, ps.game_state);
  if (game.num_vars > arena.task.variables.size()) out["k"] = game.values(ps.game_state).back();
  out["dfa"] = ps.dfa_state;
}

}  // namespace

json atoms_json(const game::Arena& arena, const game::ExplicitGame& game,
                std::uint32_t game_state) {
  json atoms = json::array();
  for (std::uint32_t a : game::true_atoms(arena.task, game.values(game_state)))
    atoms.push_back(game::atom_name(arena.task.atoms[a]));
  return atoms;
}

RunSizes run_sizes(const RunResult& r) {
  const auto stats = r.solution->stats();
  auto stat = [&](const char* k) -> std::uint64_t {
    auto it = stats.find(k);
    return it == stats.end() ? 0 : it->second;
  };
  RunSizes z;
  if (r.game) {
    z.game_states = r.game->graph.num_states();
    z.game_edges = game::reference_edges(r.game->graph, r.arena.turns);
  } else {
    z.game_states = stat("reachable_states");
  }
  if (r.product) {
    z.product_states = r.product->graph.num_states();
    z.product_edges = r.product->graph.num_edges();
  } else {
    z.product_states = stat("product_states");
  }
  return z;
}

json opt_json(const std::optional<std::uint64_t>& v) {
  return v ? json(*v) : json(nullptr);
}

json counts_json(const std::optional<synth::RegretGraphCounts>& c, const char* leaf_key) {
  if (!c)
    return {{"states", nullptr},
            {"leaves", nullptr},
            {"edges", nullptr},
            {leaf_key, nullptr},
            {"fp_layer", nullptr}};
  return {{"states", c->states},
          {"leaves", c->leaves},
          {"edges", opt_json(c->edges)},
          {leaf_key, c->leaf_values},
          {"fp_layer", c->fp_layer ? json(*c->fp_layer) : json(nullptr)}};
}

json times_json(const RunResult& r) {
  json times = json::object();
  for (const auto& [k, v] : r.times) times[k] = v;
  times["total"] = r.total_seconds();
  return times;
}

json regret_result_json(const RunResult& r) {
  const Scenario& sc = r.scenario;
  const synth::RegretReport& rep = r.regret->report();
  const auto& check = r.regret_check;
  auto it = [](const std::optional<std::uint32_t>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["format"] = kRegretResultFormat;
  j["scenario"] = sc.name.empty() ? json(nullptr) : json(sc.name);
  j["objective"] = "regret";
  j["engine"] = to_string(sc.engine);
  j["tr"] = sc.engine == synth::Engine::symbolic ? json(to_string(sc.tr)) : json(nullptr);
  j["algorithm"] = to_string(r.solver->algorithm);
  j["value"] = value_or_null(rep.regret);
  j["winning"] = rep.min_budget != dd::kInf;
  j["min_budget"] = value_or_null(rep.min_budget);
  j["budget"] = value_or_null(rep.budget);
  j["coop_value"] = value_or_null(rep.coop_value);
  j["graph_of_utility"] = counts_json(rep.graph_of_utility, "leaf_utilities");
  j["graph_of_best_response"] = counts_json(rep.graph_of_best_response, "leaf_regrets");
  j["best_alternatives"] = rep.best_alternatives ? json(*rep.best_alternatives) : json(nullptr);
  j["iterations"] = {{"minmax", it(rep.iterations.minmax)},
                     {"coop", it(rep.iterations.coop)},
                     {"regret", it(rep.iterations.regret)}};
  j["bool_vars"] = r.bool_vars;
  j["dfa_states"] = r.dfa.num_states();
  j["game"] = {{"states", r.game->graph.num_states()},
               {"edges", game::reference_edges(r.game->graph, r.arena.turns)}};
  j["time_s"] = times_json(r);
  j["verified"] = check ? json(check->ok) : json(nullptr);
  if (check) {
    j["verify_message"] = check->message;
    j["optimality_certified"] = check->optimality_certified;
  }
  json ks = json::object();
  for (const auto& [k, v] : rep.stats.to_map()) ks[k] = v;
  j["stats"] = ks;
  return j;
}

namespace {

json minmax_result_json(const RunResult& r) {
  const synth::Solution& sol = *r.solution;
  const Scenario& sc = r.scenario;
  const bool win = r.winning();
  const auto stats = sol.stats();
  const RunSizes z = run_sizes(r);
  auto or_null = [](const std::optional<std::uint64_t>& v) { return v ? json(*v) : json(nullptr); };
  const json game_sizes{{"states", z.game_states}, {"edges", or_null(z.game_edges)}};
  const json product_sizes{{"states", z.product_states}, {"edges", or_null(z.product_edges)}};

  json j;
  j["format"] = kResultFormat;
  j["scenario"] = sc.name.empty() ? json(nullptr) : json(sc.name);
  j["objective"] = to_string(sc.objective);
  j["engine"] = to_string(sc.engine);
  j["tr"] = sc.engine == synth::Engine::symbolic ? json(to_string(sc.tr)) : json(nullptr);
  j["algorithm"] = to_string(r.solver->algorithm);
  j["value"] = win ? json(sol.initial_value()) : json(nullptr);
  j["winning"] = win;
  // A solver without iterations (Dijkstra) reports null (synth/registry.hpp).
  j["iterations"] = r.solver->iterations ? json(sol.iterations()) : json(nullptr);
  j["bool_vars"] = r.bool_vars;
  j["dfa_states"] = r.dfa.num_states();
  j["game"] = game_sizes;
  j["product"] = product_sizes;
  j["time_s"] = times_json(r);
  j["verified"] = r.check ? json(r.check->ok) : json(nullptr);
  if (r.check) j["verify_message"] = r.check->message;
  json ks = json::object();
  for (const auto& [k, v] : stats) ks[k] = v;
  j["stats"] = ks;
  return j;
}

}  // namespace

json result_json(const RunResult& r) {
  json j;
  if (r.admissible) {
    // The admissible report of `solve` (docs/formats.md "quasar-admissible-result/1").
    j = admissible_json(*r.turn_game, *r.admissible, false);
    j.erase("admissible_by_state");  // product-state names; the counts say it all
    j["scenario"] = r.scenario.name.empty() ? json(nullptr) : json(r.scenario.name);
    j["product"] = {{"states", r.product->graph.num_states()},
                    {"turn_game_states", r.turn_game->num_states()},
                    {"turn_game_edges", r.turn_game->num_edges()}};
    j["time_s"] = r.total_seconds();
  } else {
    j = r.regret                               ? regret_result_json(r)
        : (r.expected || r.budget_probability) ? stochastic_result_json(r)
                                               : minmax_result_json(r);
  }
  j["warnings"] = world_warnings(r.arena);
  for (const auto& n : r.notes) j["warnings"].push_back(n);
  return j;
}

json rollout_json(const game::Arena& arena, const game::ExplicitGame& game, const play::Play& ro,
                  play::HumanPolicy policy, std::uint64_t seed) {
  // A regret play names its memory by meaning (utility, best alternative) and its values
  // "regret_value"; any other memory goes under the strategy's names.
  auto state = [&](const play::Position& ps) {
    json out;
    put_state(out, arena, game, ps);
    if (ro.regret) {
      out["utility"] = ps.memory.word[0];
      out["best_alternative"] = value_or_null(ps.memory.word[1]);
    } else if (!ro.memory.empty()) {
      // Nested: an admissible memory's "cost" is not the step's "cost".
      json m = json::object();
      for (std::size_t w = 0; w < ro.memory.size(); ++w)
        m[ro.memory[w]] = value_or_null(ps.memory.word[w]);
      out["memory"] = m;
    }
    return out;
  };
  const char* value_key = ro.regret ? "regret_value" : "value";
  json initial = state(ro.initial);
  initial[value_key] = value_or_null(ro.initial_value);
  json steps = json::array();
  for (const auto& s : ro.steps) {
    json st = state(s.before);
    st["state"] = play::format_state(arena, game, s.before.game_state);
    st["robot"] = play::format_op(arena, s.robot_op);
    st["human"] = play::format_op(arena, s.human_op);
    st[value_key] = value_or_null(s.value_before);
    if (ro.regret) {
      st["robot_best_alternative"] = value_or_null(s.note.value_or(dd::kInf));
    } else {
      st["cost"] = s.cost;
      st["cost_so_far"] = s.cost_so_far;
    }
    steps.push_back(std::move(st));
  }
  json j{{"format", ro.regret ? kRegretRolloutFormat : kRolloutFormat},
         {"policy", play::to_string(policy)},
         {"seed", seed},
         {"initial", initial},
         {"steps", steps},
         {"final", state(ro.current())},
         {"reached", ro.finished},
         {"end", ro.end}};
  if (ro.regret)
    j["regret"] = value_or_null(ro.play_regret().value_or(dd::kInf));
  else
    j["total_cost"] = ro.total_cost();
  if (ro.cut_off || ro.cycled) j["cut_off"] = true;
  return j;
}

json simulation_json(std::span<const play::SimulationStats> stats, std::uint64_t seed,
                     double epsilon) {
  json rows = json::array();
  for (const auto& s : stats) {
    json row{{"human", play::to_string(s.policy)},
             {"runs", s.runs},
             {"successes", s.successes},
             {"success_rate", s.success_rate},
             {"success_rate_ci95", s.success_rate_ci95},
             {"cut_off", s.cut_off},
             {"mean_cost", s.mean_cost ? json(*s.mean_cost) : json(nullptr)},
             {"mean_cost_ci95", s.mean_cost_ci95 ? json(*s.mean_cost_ci95) : json(nullptr)}};
    if (s.policy == play::HumanPolicy::epsilon_greedy) row["epsilon"] = epsilon;
    rows.push_back(std::move(row));
  }
  return json{{"format", kSimulationFormat}, {"seed", seed}, {"humans", rows}};
}

}  // namespace quasar::io
