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
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "common/limits.hpp"
#include "game/arena.hpp"

namespace quasar::ltlf {
class Dfa;
}

namespace quasar::game {

class Symmetry;

inline constexpr std::uint32_t kNoMove = std::numeric_limits<std::uint32_t>::max();

struct GameGraph {
  std::uint32_t initial = 0;
  std::vector<std::uint32_t> choice_begin;  ///< size num_states()+1
  std::vector<std::uint32_t> choice_op;
  std::vector<std::int64_t> choice_cost;
  std::vector<std::uint32_t> resp_begin;  ///< size num_choices()+1
  std::vector<std::uint32_t> resp_target;
  std::vector<std::uint32_t> resp_op;

  std::uint32_t num_states() const {
    return choice_begin.empty() ? 0 : std::uint32_t(choice_begin.size() - 1);
  }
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

/// The edge count as the reference reports it (REFERENCE-SEMANTICS.md §2.1 `ecount`).
/// Reactive/sequential: graph.num_edges(). Alternating (§2.6): per state, one edge per
/// robot choice plus one per human move — the human's moves appear among the responses of
/// every robot choice in the CSR graph (the human intervenes instead of whatever the robot
/// chose), but the reference counts each once.
std::uint64_t reference_edges(const GameGraph& graph, TurnModel turns);

struct ExploreOptions {
  Deadline deadline;
  /// Stop with Error(memory_limit) beyond this many states (0 = no limit).
  std::uint64_t max_states = 0;
  Progress* progress = nullptr;
  /// build_product indexes (game state, DFA state) pairs in a dense table while
  /// |S|·|Z| <= this many (4 bytes each), in a hash index beyond.
  std::uint64_t dense_product_limit = std::uint64_t(1) << 24;
  /// explore / build_compact_game: intern every state as its orbit's representative (the
  /// quotient game; game/symmetry.hpp). Null: the real game.
  const Symmetry* symmetry = nullptr;
};

/// Forward BFS of the arena's game from its initial state (state 0). States are numbered
/// in BFS order; choices follow the order of arena.robot_ops, responses the pass first and
/// then arena.human_ops order. Turn models as in arena.hpp; with a human bound the human
/// moves only while k > 0 and each move decrements k.
ExplicitGame explore(const Arena& arena, const ExploreOptions& options = {});

/// What the product needs of a DFA: its size, initial and accepting states, the
/// propositions it reads (resolved to task facts) and its transition function on letters
/// (label[i] = truth of props[i]). Lets the product be built without the ltlf module.
struct DfaView {
  std::uint32_t num_states = 0;
  std::uint32_t initial = 0;
  std::vector<std::uint8_t> accepting;  ///< size num_states
  std::vector<Proposition> props;
  std::function<std::uint32_t(std::uint32_t, std::span<const bool>)> step;
};

/// View of an ltlf::Dfa: its propositions resolved against the arena's task (aliases
/// first, then atom spellings; Error(input) naming the closest atoms when one is unknown).
DfaView dfa_view(const ltlf::Dfa& dfa, const pddl::Task& task, const AliasTable& aliases = {});

/// The reachable product of a game with a DFA (BFS from (game.initial, dfa.initial)).
/// DFA steps are cached per (DFA state, label) since labels take few distinct values.
ProductGame build_product(const ExplicitGame& game, const DfaView& dfa,
                          const ExploreOptions& options = {});

/// Label of a game state under a list of propositions.
std::vector<bool> label_of(const ExplicitGame& game, std::uint32_t state,
                           std::span<const Proposition> props);

}  // namespace quasar::game
