// quasar::synth engine choice — `--engine auto`: which registry row solves a request that
// names no engine, picked from estimates that cost nothing next to solving (the world's
// variables and operators, the DFA's size, the objective). The rule and the measurements it
// rests on are in docs/design.md ("Choosing an engine") and docs/benchmarks.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "game/arena.hpp"
#include "ltlf/dfa.hpp"
#include "synth/registry.hpp"

namespace quasar::synth {

/// What the choice reads: counted on the arena and the DFA, before any state is explored.
struct WorldEstimate {
  std::uint64_t state_variables = 0;  ///< game-state variables (with the human-bound counter)
  /// Variables with 3 or more values (an object's place, the robot's mode; not the
  /// human-bound counter): the symbolic engine's diagrams grow with their number, the
  /// explicit state count with their product.
  std::uint64_t multi_valued = 0;
  double game_states = 0;  ///< product of the variables' value counts (an upper bound)
  std::uint64_t dfa_states = 0;
  std::uint64_t robot_operators = 0;
  std::uint64_t human_operators = 0;
  /// game_states x dfa_states x (1 + human operators): the explicit engine's work scales
  /// with the human responses it enumerates per product state.
  double explicit_work = 0;
};

WorldEstimate estimate_world(const game::Arena& arena, const ltlf::Dfa& dfa);

/// The rows a request can run on, one per engine that has a row for it (the request's
/// engine is ignored; without a named algorithm the symbolic candidate is cost-layered,
/// the symbolic engine's fastest). Throws the registry's Error(usage) when no engine fits.
std::vector<SolverChoice> auto_candidates(const SolverRequest& request);

/// The row auto picked and why.
struct EngineChoice {
  SolverChoice choice;
  std::string reason;  ///< one sentence: the estimate or the request that decided
  WorldEstimate estimate;
};

/// Picks among `candidates` (from auto_candidates) for `objective` on a world estimated as
/// `estimate`: regret the explicit row; minmax, coop and qual the symbolic row when the
/// world has at most 4 multi-valued variables and explicit_work is at least 1e9, else the
/// explicit row (calibrated on the figures' sweeps: docs/benchmarks.md, "--engine auto").
EngineChoice choose_engine(const std::vector<SolverChoice>& candidates, Objective objective,
                           const WorldEstimate& estimate);

}  // namespace quasar::synth
