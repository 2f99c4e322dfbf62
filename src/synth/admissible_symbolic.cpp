// The symbolic admissible engine (admissible_symbolic.hpp).
#include "synth/admissible_symbolic.hpp"

#include <algorithm>
#include <span>

#include "common/checked.hpp"
#include "common/error.hpp"
#include "synth/admissible_values.hpp"
#include "synth/symbolic_engine.hpp"

namespace quasar::synth {
namespace {

/// The unbounded value of every turn-game state from a symbolic solution: a product state
/// reads it at its game state and DFA state; a human state (a robot choice with several
/// responses, edges of cost 0) is the max (adversarial) or min of its responses'.
std::vector<std::int64_t> turn_values(const game::ExplicitGame& g, const game::ProductGame& p,
                                      const game::TurnGame& t, const Solution& sol,
                                      bool adversarial) {
  std::vector<std::int64_t> v(t.num_states(), admissible_detail::kNoValue);
  const std::uint32_t n = p.graph.num_states();
  for (std::uint32_t s = 0; s < n; ++s) {
    const std::span<const std::uint32_t> vars(
        g.state_values.data() + std::size_t(p.game_state[s]) * g.num_vars, g.num_vars);
    const dd::Value x = p.accepting[s] ? 0 : sol.value(vars, p.dfa_state[s]);
    if (x == kOverflowCost) throw Error(ErrorKind::internal, "symbolic admissible: cost overflows");
    if (x != dd::kInf) v[s] = x;
  }
  for (std::uint32_t h = n; h < t.num_states(); ++h) {
    std::int64_t x = adversarial ? 0 : admissible_detail::kNoValue;
    if (t.edge_begin[h] == t.edge_begin[h + 1]) x = admissible_detail::kNoValue;
    for (std::uint32_t e = t.edge_begin[h]; e < t.edge_begin[h + 1]; ++e)
      x = adversarial ? std::max(x, v[t.edge_dst[e]]) : std::min(x, v[t.edge_dst[e]]);
    v[h] = x;
  }
  return v;
}

std::unique_ptr<Solution> symbolic_values(const SolveInput& in, const SolveSettings& s,
                                          Objective objective) {
  SymbolicOptions options = symbolic_options(s, SymbolicAlgorithm::cost_layered);
  options.objective = objective;
  options.domain = ProductDomain::reachable;  // the strategy is read on the reachable product
  return solve_symbolic(in.arena, in.dfa, in.dfa_view.props, options);
}

}  // namespace

void solve_admissible_symbolic_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out) {
  if (s.admissible_ranking == AdmissibleRanking::refined)
    throw Error(ErrorKind::usage,
                "--ranking refined: explicit engine only (the symbolic admissible engine "
                "solves the plain ranking)");
  std::unique_ptr<Solution> minmax, coop;
  {
    PhaseTimer t(out.times, "solve (symbolic values)", s.progress);
    minmax = symbolic_values(in, s, Objective::minmax);
    coop = symbolic_values(in, s, Objective::coop);
  }
  {
    PhaseTimer t(out.times, "product", nullptr);
    game::ExploreOptions eo;
    eo.deadline = s.deadline;
    out.product =
        std::make_shared<game::ProductGame>(game::build_product(*in.game, in.dfa_view, eo));
    out.turn_game = std::make_shared<game::TurnGame>(game::product_turn_game(*out.product));
  }
  PhaseTimer t(out.times, "solve (strategy)", s.progress);
  AdmissibleOptions ao;
  ao.objective = admissible_objective(s.objective);
  ao.count_unrolled = s.count_graphs;
  ao.deadline = s.deadline;
  const BudgetChoice choice = s.budget;
  ao.budget_of = [choice](std::optional<std::int64_t> min) {
    return admissible_budget(min, choice);
  };
  const auto& tg = *out.turn_game;
  out.admissible =
      solve_admissible_with_values(tg, ao, turn_values(*in.game, *out.product, tg, *minmax, true),
                                   turn_values(*in.game, *out.product, tg, *coop, false));
  out.admissible->iterations_adversarial = minmax->iterations();
  out.admissible->iterations_cooperative = coop->iterations();
}

}  // namespace quasar::synth
