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
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/limits.hpp"
#include "game/arena.hpp"

namespace quasar::ltlf {
class Dfa;
}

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

  /// The variable values of game state s (the one way to read them).
  std::span<const std::uint32_t> values(std::uint32_t s) const {
    return {state_values.data() + std::size_t(s) * num_vars, num_vars};
  }
};

/// Reverse edges of a game graph in CSR form: for each target state t, the responses into
/// it, [begin[t], begin[t+1]) in response order, each with its response index and its
/// choice; and each choice's state. Built by reverse_edges (optionally restricted).
struct ReverseEdges {
  std::vector<std::uint32_t> begin;         ///< size num_states()+1
  std::vector<std::uint32_t> resp;          ///< the response of each entry
  std::vector<std::uint32_t> choice;        ///< the choice of each entry
  std::vector<std::uint32_t> choice_state;  ///< per choice of the graph: its state

  std::uint32_t num_into(std::uint32_t t) const { return begin[t + 1] - begin[t]; }
  /// The choices with a response into t (once per response).
  std::span<const std::uint32_t> choices_into(std::uint32_t t) const {
    return {choice.data() + begin[t], num_into(t)};
  }
};

/// The reverse edges of any CSR graph with choice_begin / resp_begin / resp_target (a
/// GameGraph, or the regret engines' leaf graphs), keeping the responses r of choice c
/// with keep(c, r) (targets kept must be < num_states).
template <class Graph, class Keep>
ReverseEdges reverse_edges(const Graph& g, Keep keep) {
  const std::uint32_t n = std::uint32_t(g.choice_begin.size() - 1);
  const std::uint32_t nc = std::uint32_t(g.resp_begin.size() - 1);
  ReverseEdges rv;
  rv.choice_state.resize(nc);
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c)
      rv.choice_state[c] = s;
  rv.begin.assign(std::size_t(n) + 1, 0);
  for (std::uint32_t c = 0; c < nc; ++c)
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
      if (keep(c, r)) ++rv.begin[g.resp_target[r] + 1];
  for (std::size_t i = 1; i < rv.begin.size(); ++i) rv.begin[i] += rv.begin[i - 1];
  rv.resp.resize(rv.begin.back());
  rv.choice.resize(rv.begin.back());
  std::vector<std::uint32_t> fill(rv.begin.begin(), rv.begin.end() - 1);
  for (std::uint32_t c = 0; c < nc; ++c)
    for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r)
      if (keep(c, r)) {
        const std::uint32_t k = fill[g.resp_target[r]]++;
        rv.resp[k] = r;
        rv.choice[k] = c;
      }
  return rv;
}

inline ReverseEdges reverse_edges(const GameGraph& g) {
  return reverse_edges(g, [](std::uint32_t, std::uint32_t) { return true; });
}

/// Game states by their variable values (hash index; built once, then read-only).
class StateIndex {
 public:
  explicit StateIndex(const ExplicitGame& game);
  /// The game state with these values, or -1 (also for a wrong number of values).
  std::int64_t find(std::span<const std::uint32_t> values) const;

 private:
  static std::uint64_t hash(std::span<const std::uint32_t> values);
  const ExplicitGame& game_;
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_hash_;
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

/// "Label a state, step the DFA": the letter the DFA reads at a state (letter[i] = props[i]
/// holds there) and the DFA's successor on it. Keeps one letter buffer (not thread-safe;
/// one stepper per thread).
class DfaStepper {
 public:
  /// Error(usage) "<who>: incomplete DFA view" when the view cannot step.
  DfaStepper(const DfaView& dfa, const char* who);
  /// The letter at a state with these variable values (valid until the next call).
  std::span<const bool> letter(std::span<const std::uint32_t> values) const;
  /// The DFA state after z on the letter of a state with these values.
  std::uint32_t step(std::uint32_t z, std::span<const std::uint32_t> values) const {
    return dfa_.step(z, letter(values));
  }
  const DfaView& dfa() const { return dfa_; }

 private:
  const DfaView& dfa_;
  std::unique_ptr<bool[]> letter_;
};

}  // namespace quasar::game
