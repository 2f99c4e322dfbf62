// Solve reports of game files (game_file.hpp).
#include <algorithm>

#include "common/error.hpp"
#include "io/game_file.hpp"
#include "synth/explicit.hpp"
#include "synth/registry.hpp"

namespace quasar::io {
namespace {

using nlohmann::json;

json optional_json(const std::optional<std::int64_t>& v) {
  return v ? json(*v) : json(nullptr);
}

/// minmax / coop / qual through the product-game engines.
json classic_json(const game::TurnGame& game, settings::Objective objective,
                  const Deadline& deadline) {
  const game::ProductGame product = game::to_product_game(game);
  synth::ExplicitOptions eo;
  eo.deadline = deadline;
  const synth::ProductValues pv = synth::solve_product(product, objective, eo);
  json j;
  j["format"] = "quasar-game-result/1";
  j["objective"] = settings::name(objective);
  const dd::Value v0 = pv.value[game.initial];
  j["value"] = v0 == dd::kInf ? json(nullptr) : json(v0);
  j["winning"] = v0 != dd::kInf;
  j["iterations"] = pv.iterations;
  json states = json::object();
  for (std::uint32_t s = 0; s < game.num_states(); ++s) {
    json st;
    st["player"] = game.eve[s] ? "eve" : "adam";
    st["value"] = pv.value[s] == dd::kInf ? json(nullptr) : json(pv.value[s]);
    if (game.eve[s] && !game.target(s)) {
      json opt = json::array();
      for (std::uint32_t i = pv.opt_begin[s]; i < pv.opt_begin[s + 1]; ++i)
        opt.push_back(game.names[game.edge_dst[product.graph.choice_op[pv.opt_choice[i]]]]);
      st["optimal"] = opt;
    }
    states[game.names[s]] = st;
  }
  j["states"] = states;
  return j;
}

}  // namespace

synth::AdmissibleObjective admissible_objective(settings::Objective o) {
  return synth::admissible_objective(o);
}

json admissible_json(const game::TurnGame& game, const synth::AdmissibleResult& r,
                     bool list_positions) {
  const char* names[] = {"admissible", "admissible-winning", "best-effort"};
  json j;
  j["format"] = kAdmissibleResultFormat;
  j["objective"] = names[int(r.objective)];
  const bool refined = r.ranking == synth::AdmissibleRanking::refined;
  j["ranking"] = refined ? "refined" : "plain";
  j["budget"] = refined ? json(nullptr) : json(r.budget);
  j["value"] = optional_json(r.value);
  j["coop_value"] = optional_json(r.coop_value);
  j["exists"] = r.exists;
  const auto& ps = r.strategy;
  json adm;
  adm["positions"] = ps.positions.size();
  adm["allowed"] = ps.num_allowed();
  if (list_positions) {
    json list = json::array();
    for (std::size_t i = 0; i < ps.positions.size(); ++i) {
      const auto& p = ps.positions[i];
      json pj;
      pj["id"] = i;
      pj["state"] = game.names[p.state];
      pj["player"] = game.eve[p.state] ? "eve" : "adam";
      pj["cost"] = p.cost;
      pj["lock"] = p.lock;
      pj["promise"] = (p.lock || p.promise > r.budget + 1) ? json(nullptr) : json(p.promise);
      if (refined) {
        const char* region_names[] = {"winning", "safe", "hopeful", "losing"};
        pj["region"] = region_names[int(r.regions[p.state])];
      }
      json moves = json::array();
      for (const auto& m : ps.moves[i])
        moves.push_back({{"to", game.names[game.edge_dst[m.edge]]},
                         {"cost", game.edge_weight[m.edge]},
                         {"next", m.successors}});
      pj["moves"] = moves;
      list.push_back(pj);
    }
    adm["list"] = list;
  }
  j["admissible"] = adm;
  json by_state = json::object();
  const auto allowed = synth::allowed_by_state(game, ps);
  for (std::uint32_t s = 0; s < game.num_states(); ++s) {
    if (allowed[s].empty()) continue;
    json to = json::array();
    for (auto d : allowed[s]) to.push_back(game.names[d]);
    by_state[game.names[s]] = to;
  }
  j["admissible_by_state"] = by_state;
  auto count = [](const std::optional<std::uint64_t>& c) { return c ? json(*c) : json(nullptr); };
  j["graph_of_utility"] = {{"states", count(r.unrolled_states)},
                           {"edges", count(r.unrolled_edges)}};
  j["iterations"] = {{"adversarial", r.iterations_adversarial},
                     {"cooperative", r.iterations_cooperative}};
  if (refined) {
    // Reachable states per region of the ranking.
    std::uint64_t per_region[4] = {0, 0, 0, 0};
    for (const auto& p : ps.positions) ++per_region[int(r.regions[p.state])];
    j["regions"] = {{"winning", per_region[0]},
                    {"safe", per_region[1]},
                    {"hopeful", per_region[2]},
                    {"losing", per_region[3]}};
  }
  return j;
}

json solve_game_json(const game::TurnGame& game, const GameSolveOptions& options) {
  const auto o = options.objective;
  if (o == settings::Objective::regret)
    throw Error(ErrorKind::usage, "--objective regret is not available for game files");
  if (settings::is_stochastic(o))
    throw Error(ErrorKind::usage, "--objective " + std::string(settings::name(o)) +
                                      " needs a world (a game file has no human distribution)");
  if (o == settings::Objective::minmax || o == settings::Objective::coop ||
      o == settings::Objective::qual) {
    if (options.budget || !options.reg_factor.empty())
      throw Error(ErrorKind::usage,
                  "--budget / --reg-factor apply to --objective regret, admissible, "
                  "admissible-winning and best-effort");
    return classic_json(game, o, options.deadline);
  }
  synth::AdmissibleOptions ao;
  ao.objective = admissible_objective(o);
  ao.backend = options.backend;
  ao.ranking = options.ranking;
  if (options.ranking == synth::AdmissibleRanking::refined) {
    if (options.budget || !options.reg_factor.empty())
      throw Error(ErrorKind::usage,
                  "--ranking refined has no budget: drop --budget / --reg-factor");
  } else {
    ao.budget = game_budget(game, options);
  }
  ao.qualitative = options.best_effort_qualitative;
  ao.deadline = options.deadline;
  return admissible_json(game, synth::solve_admissible(game, ao), options.list_positions);
}

}  // namespace quasar::io
