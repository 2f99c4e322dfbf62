// The symbolic admissible engine (registry row "admissible-symbolic"): the min-max and
// cooperative values of the world's game x DFA on decision diagrams (the symbolic engine's
// cost-layered sweeps), the permissive strategy extracted from them on the reachable
// product as a turn game (admissible.hpp's rules, the fast backend's positions).
#pragma once

#include "synth/registry.hpp"

namespace quasar::synth {

void solve_admissible_symbolic_row(const SolveInput& in, const SolveSettings& s, SolveOutput& out);

}  // namespace quasar::synth
