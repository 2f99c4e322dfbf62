// Internal to the admissible engines: the refined ranking of admissible strategies
// (arXiv 2410.04573; docs/semantics.md §8 "Refined ranking"), budget-free and memoryless:
// per state its region and per edge whether the ranking allows it.
#pragma once

#include <cstdint>
#include <vector>

#include "synth/admissible.hpp"

namespace quasar::synth::admissible_detail {

struct RefinedRanking {
  /// Unbounded min-max and cooperative values (kNoValue = the target cannot be reached).
  std::vector<std::int64_t> aval, cval;
  /// Winning region: the least cooperative cost along worst-case optimal robot moves.
  std::vector<std::int64_t> wcoop;
  /// Safe region: the cooperative value of the game restricted to it.
  std::vector<std::int64_t> safe_coop;
  /// The min-max value of the hopeful game (no move from outside the losing region into it).
  std::vector<std::int64_t> hope_aval;
  std::vector<RefinedRegion> region;
  /// Per edge: a robot edge the ranking allows (every human edge: 1).
  std::vector<std::uint8_t> allowed;
};

RefinedRanking refined_ranking(const game::TurnGame& game, const Deadline& deadline);

/// The permissive strategy of the ranking: one position per state reachable from the
/// initial one along allowed robot moves and every human move (cost 0, no promise).
PermissiveStrategy refined_strategy(const game::TurnGame& game, const RefinedRanking& ranking);

}  // namespace quasar::synth::admissible_detail
