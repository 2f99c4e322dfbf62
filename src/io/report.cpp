// JSON reports (see report.hpp).
#include "io/report.hpp"

#include "io/scenario.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

json value_or_null(dd::Value v) {
  return v == dd::kInf ? json(nullptr) : json(v);
}

std::span<const std::uint32_t> values_of(const game::ExplicitGame& g, std::uint32_t s) {
  return {g.state_values.data() + std::size_t(s) * g.num_vars, g.num_vars};
}

/// atoms, k (bounded games only) and dfa of a product state, added to `out`.
void put_state(json& out, const game::Arena& arena, const game::ExplicitGame& game,
               const play::PlayState& ps) {
  out["atoms"] = atoms_json(arena, game, ps.game_state);
  if (game.num_vars > arena.task.variables.size()) out["k"] = values_of(game, ps.game_state).back();
  out["dfa"] = ps.dfa_state;
}

}  // namespace

json atoms_json(const game::Arena& arena, const game::ExplicitGame& game,
                std::uint32_t game_state) {
  json atoms = json::array();
  for (std::uint32_t a : game::true_atoms(arena.task, values_of(game, game_state)))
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
  json j = r.regret ? regret_result_json(r) : minmax_result_json(r);
  j["warnings"] = world_warnings(r.arena);
  for (const auto& n : r.notes) j["warnings"].push_back(n);
  return j;
}

json rollout_json(const game::Arena& arena, const game::ExplicitGame& game, const play::Rollout& ro,
                  play::HumanPolicy policy, std::uint64_t seed) {
  json initial;
  put_state(initial, arena, game, ro.initial);
  initial["value"] = value_or_null(ro.initial_value);
  json steps = json::array();
  for (const auto& s : ro.steps) {
    json st;
    st["state"] = play::format_state(arena, game, s.before.game_state);
    put_state(st, arena, game, s.before);
    st["robot"] = play::format_op(arena, s.robot_op);
    st["human"] = play::format_op(arena, s.human_op);
    st["cost"] = s.cost;
    st["cost_so_far"] = s.cost_so_far;
    st["value"] = value_or_null(s.value_before);
    steps.push_back(std::move(st));
  }
  json last;
  put_state(last, arena, game, ro.steps.empty() ? ro.initial : ro.steps.back().after);
  return json{{"format", kRolloutFormat},
              {"policy", play::to_string(policy)},
              {"seed", seed},
              {"initial", initial},
              {"steps", steps},
              {"final", last},
              {"reached", ro.reached},
              {"end", ro.end},
              {"total_cost", ro.steps.empty() ? 0 : ro.steps.back().cost_so_far}};
}

json regret_rollout_json(const game::Arena& arena, const game::ExplicitGame& game,
                         const play::RegretRollout& ro, play::HumanPolicy policy,
                         std::uint64_t seed) {
  auto state = [&](const play::RegretPlayState& ps) {
    json out;
    put_state(out, arena, game, play::PlayState{ps.game_state, ps.dfa_state});
    out["utility"] = ps.u;
    out["best_alternative"] = value_or_null(ps.b);
    return out;
  };
  json initial = state(ro.initial);
  initial["regret_value"] = value_or_null(ro.initial_value);
  json steps = json::array();
  for (const auto& s : ro.steps) {
    json st = state(s.before);
    st["state"] = play::format_state(arena, game, s.before.game_state);
    st["regret_value"] = value_or_null(s.value_before);
    st["robot"] = play::format_op(arena, s.robot_op);
    st["robot_best_alternative"] = value_or_null(s.best_alternative);
    st["human"] = play::format_op(arena, s.human_op);
    steps.push_back(std::move(st));
  }
  return json{{"format", kRegretRolloutFormat},
              {"policy", play::to_string(policy)},
              {"seed", seed},
              {"initial", initial},
              {"steps", steps},
              {"final", state(ro.steps.empty() ? ro.initial : ro.steps.back().after)},
              {"reached", ro.reached},
              {"end", ro.end},
              {"regret", value_or_null(ro.final_regret)}};
}

}  // namespace quasar::io
