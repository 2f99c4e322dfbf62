// quasar::game explicit games — the reachable game graph and its product with a DFA, in
// compact CSR arrays. The synth module's explicit engines and the strategy checker read
// only these types.
//
// Shape (both graphs): state s has robot choices [choice_begin[s], choice_begin[s+1]);
// choice c is robot operator choice_op[c] (index into task.operators) with cost
// choice_cost[c], and its human responses are [resp_begin[c], resp_begin[c+1]): response r
// leads to resp_target[r] by human operator resp_op[r] (kNoMove = the human passes; the
// pass response, when available, comes first).
//
// Contract for the synth module; the game module owns this header and may add to it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "game/arena.hpp"

namespace quasar::game {

inline constexpr std::uint32_t kNoMove = std::numeric_limits<std::uint32_t>::max();

struct GameGraph {
  std::uint32_t initial = 0;
  std::vector<std::uint32_t> choice_begin;  ///< size num_states()+1
  std::vector<std::uint32_t> choice_op;
  std::vector<std::int64_t> choice_cost;
  std::vector<std::uint32_t> resp_begin;  ///< size num_choices()+1
  std::vector<std::uint32_t> resp_target;
  std::vector<std::uint32_t> resp_op;

  std::uint32_t num_states() const { return choice_begin.empty() ? 0 : std::uint32_t(choice_begin.size() - 1); }
  std::uint32_t num_choices() const { return std::uint32_t(choice_op.size()); }
  /// Edges as the reference counts them: Σ over choices of the number of responses.
  std::uint64_t num_edges() const { return resp_target.size(); }
};

/// The reachable game of an arena (no task). Game state i has the variable values
/// state_values[i * num_vars .. (i+1) * num_vars) (num_vars = task variables, plus one
/// trailing counter when the arena has a human bound).
struct ExplicitGame {
  GameGraph graph;
  std::uint32_t num_vars = 0;
  std::vector<std::uint32_t> state_values;
};

/// Product of an ExplicitGame with a DFA: product state p = (game_state[p], dfa_state[p]).
/// Initial: (game initial, DFA initial) — its label is never read; a step to game state s'
/// moves the DFA by the label of s'. Accepting product states have no robot choices.
struct ProductGame {
  GameGraph graph;
  std::vector<std::uint32_t> game_state;
  std::vector<std::uint32_t> dfa_state;
  std::vector<std::uint8_t> accepting;
  std::uint64_t num_accepting() const;
};

}  // namespace quasar::game
