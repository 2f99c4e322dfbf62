// The stochastic strategy file (see stochastic_strategy.hpp).
#include "io/stochastic_strategy.hpp"

#include <map>

#include "common/error.hpp"
#include "io/report.hpp"
#include "play/rollout.hpp"

namespace quasar::io {

using nlohmann::json;

namespace {

/// A position of the strategy: product state and energy spent (0 for expected).
using Pos = std::pair<std::uint32_t, std::int64_t>;

struct Walk {
  std::vector<Pos> order;
  std::map<Pos, std::size_t> id;
  std::size_t add(const Pos& p) {
    auto [it, fresh] = id.emplace(p, order.size());
    if (fresh) order.push_back(p);
    return it->second;
  }
};

std::uint32_t choice_at(const RunResult& r, const Pos& p) {
  if (r.expected) return r.expected->strategy.at(p.first);
  return r.budget_probability->strategy.at(r.budget_probability->index(p.first, p.second));
}

const Rational& value_at(const RunResult& r, const Pos& p) {
  return stochastic_value(r, p.first, p.second);
}

/// The human's responses of product choice c with their probabilities (the MDP's outcomes:
/// one per target; `human` names the first human move there, or "pass").
json successors_json(const RunResult& r, std::uint32_t c, std::int64_t after, Walk& walk) {
  const synth::StochasticMdp& m = *r.mdp;
  json out = json::array();
  for (std::uint32_t o = m.out_begin[c]; o < m.out_begin[c + 1]; ++o) {
    const std::uint32_t t = m.out_target[o];
    out.push_back({{"human", outcome_human(r, c, t)},
                   {"probability", m.out_prob[o].to_string()},
                   {"to", walk.add({t, after})}});
  }
  return out;
}

json position_json(const RunResult& r, const Pos& p, std::size_t id, Walk& walk) {
  const std::uint32_t gs = r.product->game_state[p.first];
  json j;
  j["id"] = id;
  j["values"] = std::vector<std::uint32_t>(r.game->values(gs).begin(), r.game->values(gs).end());
  j["atoms"] = atoms_json(r.arena, *r.game, gs);
  j["dfa"] = r.product->dfa_state[p.first];
  if (r.budget_probability) j["spent"] = p.second;
  const bool goal = r.product->accepting[p.first] != 0;
  j["accepting"] = goal;
  j["value_exact"] = value_at(r, p).to_string();
  const std::uint32_t c = goal ? synth::kNoChoice : choice_at(r, p);
  const std::int64_t after = c == synth::kNoChoice ? 0 : p.second + r.mdp->choice_cost[c];
  if (c == synth::kNoChoice || (r.budget_probability && after > r.budget_probability->budget)) {
    j["action"] = nullptr;
    j["successors"] = json::array();
    return j;
  }
  const std::uint32_t op = r.product->graph.choice_op[c];
  j["action"] = {
      {"name", play::format_op(r.arena, op)}, {"op", op}, {"cost", r.mdp->choice_cost[c]}};
  j["successors"] = successors_json(r, c, r.budget_probability ? after : 0, walk);
  return j;
}

}  // namespace

std::string outcome_human(const RunResult& r, std::uint32_t c, std::uint32_t t) {
  const game::GameGraph& g = r.product->graph;
  for (std::uint32_t k = g.resp_begin[c]; k < g.resp_begin[c + 1]; ++k)
    if (g.resp_target[k] == t)
      return g.resp_op[k] == game::kNoMove ? "pass" : play::format_op(r.arena, g.resp_op[k]);
  return "pass";
}

const Rational& stochastic_value(const RunResult& r, std::uint32_t state, std::int64_t spent) {
  if (r.expected)
    return r.expected->initial_almost_sure ? r.expected->expected.at(state)
                                           : r.expected->probability.at(state);
  return r.budget_probability->probability.at(r.budget_probability->index(state, spent));
}

json stochastic_strategy_json(const RunResult& r) {
  if (!r.mdp || !(r.expected || r.budget_probability))
    throw Error(ErrorKind::usage, "stochastic strategy file: the run is not stochastic");
  json j;
  j["format"] = kStochasticStrategyFormat;
  j["objective"] = to_string(r.scenario.objective);
  j["intervention_probability"] = r.human.intervention.to_string();
  json weights = json::object();
  for (const auto& [k, w] : r.human.weights) weights[k] = w.to_string();
  j["weights"] = weights;
  if (r.budget_probability) j["budget"] = r.budget_probability->budget;
  j["what"] = r.expected && r.expected->initial_almost_sure ? "expected energy still to pay"
              : r.expected                                  ? "probability to finish"
                           : "probability to finish within the budget";
  Walk walk;
  walk.add({r.product->graph.initial, 0});
  json positions = json::array();
  for (std::size_t i = 0; i < walk.order.size(); ++i)
    positions.push_back(position_json(r, walk.order[i], i, walk));  // walk grows as it goes
  j["value_exact"] = positions[0]["value_exact"];
  j["positions"] = positions;
  return j;
}

namespace {

synth::StochasticCheck failed(const std::string& why) {
  synth::StochasticCheck c;
  c.message = "the strategy file does not fit the run: " + why;
  return c;
}

}  // namespace

synth::StochasticCheck check_stochastic_strategy_file(const RunResult& r, const json& f,
                                                      const Deadline& deadline) {
  if (!r.mdp || !(r.expected || r.budget_probability))
    throw Error(ErrorKind::usage, "stochastic strategy file: the run is not stochastic");
  try {
    if (f.at("format") != kStochasticStrategyFormat)
      return failed("format is not " + std::string(kStochasticStrategyFormat));
    if (f.at("objective") != to_string(r.scenario.objective)) return failed("another objective");
    if (Rational::parse(f.at("intervention_probability").get<std::string>(), "P") !=
        r.human.intervention)
      return failed("another intervention probability");
    const std::int64_t budget = r.budget_probability ? f.at("budget").get<std::int64_t>() : 0;
    if (r.budget_probability && budget != r.budget_probability->budget)
      return failed("another budget");
    const game::StateIndex states(*r.game);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> product_of;
    for (std::uint32_t p = 0; p < r.product->graph.num_states(); ++p)
      product_of[{r.product->game_state[p], r.product->dfa_state[p]}] = p;
    const std::uint32_t n = r.product->graph.num_states();
    const std::size_t cells = r.budget_probability ? std::size_t(n) * std::size_t(budget + 1) : n;
    std::vector<std::uint32_t> strategy(cells, synth::kNoChoice);
    std::vector<Rational> values(cells);
    auto cell = [&](std::uint32_t p, std::int64_t e) {
      return r.budget_probability ? std::size_t(p) * std::size_t(budget + 1) + std::size_t(e)
                                  : std::size_t(p);
    };
    for (const json& pos : f.at("positions")) {
      const auto vals = pos.at("values").get<std::vector<std::uint32_t>>();
      const std::int64_t gs = states.find(vals);
      const auto it = product_of.find(
          {std::uint32_t(std::max<std::int64_t>(gs, 0)), pos.at("dfa").get<std::uint32_t>()});
      if (gs < 0 || it == product_of.end())
        return failed("position " + pos.at("id").dump() + " is not a state of the product");
      const std::int64_t e = r.budget_probability ? pos.at("spent").get<std::int64_t>() : 0;
      if (e < 0 || e > budget) return failed("position " + pos.at("id").dump() + ": spent");
      const std::size_t at = cell(it->second, e);
      values[at] = Rational::parse(pos.at("value_exact").get<std::string>(), "value_exact");
      if (pos.at("action").is_null()) continue;
      const auto op = pos.at("action").at("op").get<std::uint32_t>();
      const game::GameGraph& g = r.product->graph;
      for (std::uint32_t c = g.choice_begin[it->second]; c < g.choice_begin[it->second + 1]; ++c)
        if (g.choice_op[c] == op) strategy[at] = c;
      if (strategy[at] == synth::kNoChoice)
        return failed("position " + pos.at("id").dump() + ": the action is not enabled there");
    }
    const Rational claimed = Rational::parse(f.at("value_exact").get<std::string>(), "value");
    if (r.budget_probability) {
      synth::BudgetResult b;
      b.budget = budget;
      b.initial = r.product->graph.initial;
      b.strategy = std::move(strategy);
      b.probability = std::move(values);
      if (b.value() != claimed) return failed("value_exact is not the start's value");
      return synth::check_budget(*r.product, r.arena, r.human, b, deadline);
    }
    synth::ExpectedResult e;
    e.initial = r.product->graph.initial;
    e.initial_almost_sure = r.expected->initial_almost_sure;
    e.strategy = std::move(strategy);
    (e.initial_almost_sure ? e.expected : e.probability) = std::move(values);
    if ((e.initial_almost_sure ? e.value() : e.max_probability()) != claimed)
      return failed("value_exact is not the start's value");
    return synth::check_expected(*r.product, r.arena, r.human, e, deadline);
  } catch (const json::exception& x) {
    return failed(std::string("malformed (") + x.what() + ")");
  } catch (const Error& x) {
    if (x.kind() == ErrorKind::time_limit) throw;
    return failed(x.message());
  }
}

}  // namespace quasar::io
