// quasar::game turn-based games given as graphs (the `quasar-game/1` input format,
// docs/formats.md): every state belongs to one player, the robot (eve) or the human
// (adam); edges carry non-negative integer costs; the robot's goal is to reach one of
// its target states (eve-owned accepting states) at least total cost.
//
// Contract for io (the loader) and synth (the admissible engines); the game module owns
// this header and may add to it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "game/explicit_game.hpp"

namespace quasar::game {

struct TurnGame {
  std::vector<std::string> names;
  std::vector<std::uint8_t> eve;        ///< 1 = robot state, 0 = human state
  std::vector<std::uint8_t> accepting;  ///< as given (adam-owned ones are not targets)
  std::uint32_t initial = 0;
  /// Out-edges of state s: [edge_begin[s], edge_begin[s+1]), in input order.
  std::vector<std::uint32_t> edge_begin;
  std::vector<std::uint32_t> edge_dst;
  std::vector<std::int64_t> edge_weight;

  std::uint32_t num_states() const { return std::uint32_t(names.size()); }
  std::uint32_t num_edges() const { return std::uint32_t(edge_dst.size()); }
  /// The robot's targets: eve-owned accepting states. A play ends on reaching one.
  bool target(std::uint32_t s) const { return eve[s] && accepting[s]; }
};

/// Builds a TurnGame from an edge list (src, dst, weight); edges keep their order per
/// source. Error(input) on an index out of range or a negative weight.
struct TurnEdge {
  std::uint32_t src, dst;
  std::int64_t weight;
};
TurnGame make_turn_game(std::vector<std::string> names, std::vector<std::uint8_t> eve,
                        std::vector<std::uint8_t> accepting, std::uint32_t initial,
                        const std::vector<TurnEdge>& edges);

/// The same game as a ProductGame, so that the min-max, cooperative and qualitative
/// engines solve it: product state i < num_states() is game state i (targets are the
/// accepting product states, without choices); a robot state has one choice per edge
/// (its cost, one response to the destination); a human state has one choice of cost 0
/// whose responses are its edges — an edge of cost w > 0 goes through an extra robot
/// state (index >= num_states()) with the single choice of cost w. Values at the first
/// num_states() product states are the game's. Choice operator ids are edge indices
/// (robot states) and kNoMove (human states and the extra states).
ProductGame to_product_game(const TurnGame& game);

/// A product game as a turn-based game: product state p is robot state "p<p>" (a target
/// when accepting); a robot choice with one response is an edge to it at the choice's
/// cost, one with several responses an edge to human state "p<p>c<c>" whose edges (cost
/// 0) are the responses.
TurnGame product_turn_game(const ProductGame& product);

}  // namespace quasar::game
