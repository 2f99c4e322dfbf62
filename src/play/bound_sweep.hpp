// quasar::play bound sweeps — the min-max and cooperative values of a game for every human
// bound K at once, on the game without an intervention counter: V_K is a least fixed point
// in which the pass stays at K and a human move leads to V_{K-1}, so each K is one
// Dijkstra-like pass over the same product instead of a solve of a game K + 1 times larger.
#pragma once

#include <cstdint>
#include <vector>

#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "game/explicit_game.hpp"

namespace quasar::play {

struct BoundValues {
  std::uint32_t human_bound = 0;
  dd::Value min_budget = dd::kInf;  ///< min-max value of the initial state with bound K
  dd::Value coop_value = dd::kInf;  ///< cooperative value with bound K
};

/// K = 0 … max_k on `unbounded` (explored with no human bound), stopping early after the
/// first K with no winning strategy or when both value functions equal those of K − 1
/// (then every larger K gives the same). `stable` says whether it stopped for that reason.
struct BoundSweep {
  std::vector<BoundValues> points;
  bool stable = false;
};
BoundSweep sweep_human_bound(const game::ExplicitGame& unbounded, const game::DfaView& dfa,
                             std::uint32_t max_k, const Deadline& deadline = {});

}  // namespace quasar::play
