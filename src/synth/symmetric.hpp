// quasar::synth symmetric solution — a Solution of the quotient game (game/symmetry.hpp)
// read on real states: the value of a state is its representative's, and an optimal
// operator at the representative π(s) maps back to π⁻¹ of it at s. So the checker,
// strategies, rollouts and writers see the real game.
#pragma once

#include <memory>

#include "game/symmetry.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

/// Wraps the quotient's solution; keeps `symmetry` alive with it.
std::unique_ptr<Solution> symmetric_solution(std::unique_ptr<Solution> quotient,
                                             std::shared_ptr<const game::Symmetry> symmetry);

}  // namespace quasar::synth
