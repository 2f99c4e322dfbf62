// The JSON report of a stochastic run (see report.hpp, docs/formats.md).
#include "io/report.hpp"
#include "io/scenario.hpp"

namespace quasar::io {

using nlohmann::json;

namespace {

/// A rational as a JSON number (nearest double) and its exact text.
void put_exact(json& j, const std::string& key, const Rational& v) {
  j[key] = v.to_double();
  j[key + "_exact"] = v.to_string();
}

}  // namespace

json stochastic_result_json(const RunResult& r) {
  const Scenario& sc = r.scenario;
  json j;
  j["format"] = kStochasticResultFormat;
  j["scenario"] = sc.name.empty() ? json(nullptr) : json(sc.name);
  j["objective"] = to_string(sc.objective);
  j["engine"] = to_string(sc.engine);
  const bool symbolic = sc.engine == synth::Engine::symbolic;
  j["algorithm"] = r.expected
                       ? (symbolic ? "add-value-iteration+policy-iteration" : "policy-iteration")
                       : (symbolic ? "add-recursion+backward-recursion" : "backward-recursion");
  json weights = json::object();
  for (const auto& [k, w] : r.human.weights) weights[k] = w.to_string();
  j["human_model"] = {{"model", "stochastic"},
                      {"intervention_probability", r.human.intervention.to_string()},
                      {"weights", weights}};
  j["precision"] = 0;  // exact rationals throughout
  if (r.expected) {
    const synth::ExpectedResult& e = *r.expected;
    if (e.initial_almost_sure) {
      put_exact(j, "value", e.value());
      j["probability"] = 1;
    } else {
      j["value"] = nullptr;
      j["value_exact"] = nullptr;
      put_exact(j, "max_probability", e.max_probability());
    }
    std::uint64_t as = 0;
    for (std::uint8_t b : e.almost_sure) as += b;
    j["almost_sure_states"] = as;
    j["policy_iterations"] = e.policy_iterations;
  } else {
    const synth::BudgetResult& b = *r.budget_probability;
    put_exact(j, "value", b.value());
    j["budget"] = b.budget;
  }
  const auto& sym = r.expected ? r.expected->symbolic : r.budget_probability->symbolic;
  if (sym) {
    json js = {{"region_rounds", sym->region_rounds},
               {"value_rounds", sym->value_rounds},
               {"scale", 1 << 20},
               {"exact_model", sym->exact_model}};
    if (r.expected) {
      js["almost_sure_states"] = sym->almost_sure_states;
      js["proposal_optimal"] = sym->proposal_optimal;
    } else {
      js.erase("region_rounds");
    }
    if (sym->lower_bound)
      put_exact(js, "lower_bound", *sym->lower_bound);
    else
      js["lower_bound"] = nullptr;
    j["symbolic"] = js;
  }
  j["winning"] = r.winning();
  j["dfa_states"] = r.dfa.num_states();
  j["game"] = {{"states", r.game->graph.num_states()},
               {"edges", game::reference_edges(r.game->graph, r.arena.turns)}};
  j["product"] = {{"states", r.product->graph.num_states()},
                  {"edges", r.product->graph.num_edges()}};
  j["mdp"] = {{"states", r.mdp->num_states()},
              {"choices", r.mdp->num_choices()},
              {"outcomes", r.mdp->out_target.size()}};
  json times = json::object();
  for (const auto& [k, v] : r.times) times[k] = v;
  times["total"] = r.total_seconds();
  j["time_s"] = times;
  const auto& check = r.stochastic_check;
  j["verified"] = check ? json(check->ok) : json(nullptr);
  if (check) j["verify_message"] = check->message;
  return j;
}

}  // namespace quasar::io
