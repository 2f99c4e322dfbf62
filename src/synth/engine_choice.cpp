// The choice of `--engine auto` (see engine_choice.hpp).
#include "synth/engine_choice.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "common/error.hpp"

namespace quasar::synth {

WorldEstimate estimate_world(const game::Arena& arena, const ltlf::Dfa& dfa) {
  WorldEstimate e;
  e.game_states = 1;
  const std::vector<std::uint32_t> sizes = arena.state_domain_sizes();
  for (std::size_t v = 0; v < sizes.size(); ++v) {
    ++e.state_variables;
    // The human-bound counter (the last variable, when bounded) multiplies the states but
    // adds a few bits the diagrams hardly feel: not counted as multi-valued.
    const bool counter = arena.human_bound && v + 1 == sizes.size();
    if (sizes[v] >= 3 && !counter) ++e.multi_valued;
    e.game_states *= sizes[v];  // a double: an estimate, it may exceed any integer type
  }
  e.dfa_states = dfa.num_states();
  e.robot_operators = arena.robot_ops.size();
  e.human_operators = arena.human_ops.size();
  e.explicit_work = e.game_states * static_cast<double>(e.dfa_states) *
                    (1.0 + static_cast<double>(e.human_operators));
  return e;
}

namespace {

// The thresholds of choose_engine. On the figures' many-location worlds (3 boxes: 4
// multi-valued variables) the symbolic cost-layered row overtakes the compact explicit
// store between varying_locs p08 (explicit_work 5.9e8) and p09 (1.9e9); with more boxes
// the symbolic engine lost on every measured point.
constexpr std::uint64_t kSymbolicMaxMultiValued = 4;
constexpr double kSymbolicWork = 1.0e9;

bool has_row(Objective objective, Engine engine, std::optional<Algorithm> algorithm) {
  for (const auto& r : solver_rows())
    if (r.engine == engine && r.objectives.contains(objective) &&
        (!algorithm || r.algorithm == *algorithm))
      return true;
  return false;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

}  // namespace

std::vector<SolverChoice> auto_candidates(const SolverRequest& request) {
  std::vector<SolverChoice> out;
  std::optional<Error> first, of_algorithm;
  for (Engine engine : {Engine::explicit_state, Engine::symbolic}) {
    SolverRequest q = request;
    q.engine = engine;
    // The symbolic engine's fastest algorithm where the user named none (its own default,
    // vi, keeps the reference's iteration counts for --engine symbolic).
    if (engine == Engine::symbolic && !q.algorithm && !q.store &&
        has_row(q.objective, engine, Algorithm::cost_layered))
      q.algorithm = Algorithm::cost_layered;
    try {
      out.push_back(choose_solver(q));
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::usage) throw;
      if (!first) first = e;
      // The message of the engine that has the named algorithm says what fits there.
      bool has_algorithm = false;
      for (const auto& r : solver_rows())
        has_algorithm |=
            request.algorithm && r.engine == engine && r.algorithm == *request.algorithm;
      if (has_algorithm && !of_algorithm) of_algorithm = e;
    }
  }
  if (out.empty()) throw of_algorithm ? *of_algorithm : *first;
  return out;
}

EngineChoice choose_engine(const std::vector<SolverChoice>& candidates, Objective objective,
                           const WorldEstimate& estimate) {
  if (candidates.empty()) throw Error(ErrorKind::internal, "choose_engine: no candidate");
  EngineChoice c;
  c.estimate = estimate;
  const SolverChoice* explicit_row = nullptr;
  const SolverChoice* symbolic_row = nullptr;
  for (const auto& s : candidates)
    (s.row->engine == Engine::symbolic ? symbolic_row : explicit_row) = &s;
  if (!explicit_row || !symbolic_row) {
    c.choice = candidates.front();
    c.reason = std::string("only the ") + settings::name(c.choice.row->engine) +
               " engine has a solver for this request";
    return c;
  }
  if (settings::is_stochastic(objective) || objective == Objective::admissible ||
      objective == Objective::admissible_winning || objective == Objective::best_effort) {
    // The symbolic rows of these objectives still build the explicit product (to certify
    // the stochastic value on its chain, to extract the permissive strategy): the explicit
    // row does the same work without the decision diagrams.
    c.choice = *explicit_row;
    c.reason = std::string("--objective ") + settings::name(objective) +
               ": the explicit engine (the symbolic one also builds the explicit product)";
    return c;
  }
  if (objective == Objective::regret) {
    c.choice = *explicit_row;
    c.reason = "regret: the explicit engine's solver was the faster on every measured world";
    return c;
  }
  const std::string work = "estimated explicit work " + short_number(estimate.explicit_work) +
                           " (" + short_number(estimate.game_states) + " states x " +
                           std::to_string(estimate.dfa_states) + " DFA states x " +
                           std::to_string(estimate.human_operators + 1) + " human moves)";
  const std::string vars = std::to_string(estimate.multi_valued) + " multi-valued variables";
  if (estimate.multi_valued > kSymbolicMaxMultiValued) {
    c.choice = *explicit_row;
    c.reason = vars + " (more than " + std::to_string(kSymbolicMaxMultiValued) +
               "): decision diagrams grow with each";
  } else if (estimate.explicit_work >= kSymbolicWork) {
    c.choice = *symbolic_row;
    c.reason = work + " at least " + short_number(kSymbolicWork) + " with " + vars;
  } else {
    c.choice = *explicit_row;
    c.reason = work + " below " + short_number(kSymbolicWork);
  }
  return c;
}

}  // namespace quasar::synth
