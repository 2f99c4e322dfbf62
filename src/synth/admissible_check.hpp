// quasar::synth independent checker of permissive strategies (admissible.hpp). It shares
// no code with the engines: values are recomputed by a cost-layered fixpoint (layers k = B
// down to 0, a Gauss-Seidel sweep inside each layer for the zero-cost edges), and every
// position's allowed moves and successor positions are re-derived from the rules of
// docs/semantics.md. It rejects a strategy that allows one move the rules do not (a
// dominated move), misses an allowed one, or has a wrong or missing successor position.
#pragma once

#include <string>

#include "synth/admissible.hpp"

namespace quasar::synth {

struct AdmissibleCheck {
  bool ok = false;
  std::string message;  ///< the first problem found, or a summary
};

AdmissibleCheck check_admissible(const game::TurnGame& game, AdmissibleObjective objective,
                                 std::int64_t budget, bool best_effort_qualitative,
                                 const PermissiveStrategy& strategy, const Deadline& deadline = {});

/// The refined ranking (AdmissibleRanking::refined): one position per reachable state, and
/// at each robot state exactly the moves of docs/semantics.md §8 "Refined ranking".
AdmissibleCheck check_refined(const game::TurnGame& game, const PermissiveStrategy& strategy,
                              const Deadline& deadline = {});

}  // namespace quasar::synth
