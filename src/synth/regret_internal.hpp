// Internal helpers of the explicit regret engines (regret_explicit.cpp, regret_fast.cpp):
// product-state lookup by state values, the graph of utility and graph of best response
// as explicit CSR graphs built by the reference's utility-layer BFS (with its counts), and
// synchronous value iteration on graphs whose leaves carry values. Not part of the
// contract (regret.hpp); the checker (regret_checker.cpp) deliberately does not use it.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/checked.hpp"
#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "game/explicit_game.hpp"
#include "synth/regret.hpp"

namespace quasar::synth::regret_detail {

inline constexpr std::uint32_t kTrap = UINT32_MAX;

/// a + b, infinity absorbing; Error(usage) when a finite sum does not fit.
inline dd::Value add_exact(dd::Value a, dd::Value b) {
  return quasar::add_exact(a, b, ErrorKind::usage, "regret: value overflows 64-bit integers");
}

/// (state values, DFA state) -> index of the full product (s * num_dfa + z), or -1.
class ProductIndex {
 public:
  ProductIndex(const game::ExplicitGame& game, std::uint32_t num_dfa)
      : states_(game), num_dfa_(num_dfa) {}
  std::int64_t find(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const {
    if (dfa_state >= num_dfa_) return -1;
    const std::int64_t s = states_.find(state);
    return s < 0 ? -1 : s * num_dfa_ + dfa_state;
  }

 private:
  game::StateIndex states_;
  std::uint32_t num_dfa_;
};

/// A graph whose leaves carry values: state x has choices [choice_begin[x],
/// choice_begin[x+1]) (empty for leaves); choice c has responses [resp_begin[c],
/// resp_begin[c+1]) with targets resp_target (kTrap = the losing trap). Edge weights 0.
struct LeafGraph {
  std::vector<std::uint32_t> choice_begin{0};
  std::vector<std::uint32_t> resp_begin{0};
  std::vector<std::uint32_t> resp_target;
  std::vector<dd::Value> leaf_value;  ///< per state; kInf for non-leaves
  std::vector<std::uint8_t> is_leaf;
  std::uint32_t num_states() const { return std::uint32_t(is_leaf.size()); }
};

struct LeafValues {
  std::vector<dd::Value> w;  ///< W* per state
  std::vector<dd::Value> q;  ///< Q* per choice (min or max over responses of W*)
  std::uint32_t iterations = 0;
};

/// Synchronous VI (§5.1 counting): W_0 = leaf values (∞ elsewhere), Q = min_h / max_h W
/// (max: ∞ if any response is ∞; the trap is ∞), W_{k+1} = min(W_k, min_c Q_k).
LeafValues leaf_value_iteration(const LeafGraph& g, bool adversarial, const Deadline& deadline,
                                const char* phase);

/// G^u over the full product (states (p, u)); per G^u choice the product choice it copies.
struct UtilityGraph {
  LeafGraph graph;
  std::vector<std::uint32_t> prod;         ///< product state per G^u state
  std::vector<dd::Value> util;             ///< utility per G^u state
  std::vector<std::uint32_t> choice_prod;  ///< product choice per G^u choice
  RegretGraphCounts counts;
  std::uint32_t initial = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> index;  ///< p * (B+1) + u -> state
  dd::Value budget = 0;
  std::uint32_t num_states() const { return std::uint32_t(prod.size()); }
  std::int64_t find(std::uint32_t p, dd::Value u) const;
};

UtilityGraph build_graph_of_utility(const game::ProductGame& product, dd::Value budget,
                                    std::int64_t c_max, const RegretOptions& options);

/// G^br over G^u (states (x, b)), given ba per G^u choice (kInf = none).
struct BestResponseGraph {
  LeafGraph graph;
  std::vector<std::uint32_t> utility_state;  ///< G^u state per G^br state
  std::vector<dd::Value> b;                  ///< best alternative so far per G^br state
  RegretGraphCounts counts;
  std::uint32_t initial = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> index;  ///< key(x, b) -> state
  static std::uint64_t key(std::uint32_t x, dd::Value b);
  std::int64_t find(std::uint32_t x, dd::Value b) const;
};

BestResponseGraph build_graph_of_best_response(const UtilityGraph& utility_graph,
                                               std::span<const dd::Value> best_alternative,
                                               std::int64_t c_max, const RegretOptions& options,
                                               std::uint64_t states_before);

/// c_max of §3: the largest robot operator cost of the arena (of the game if it has none).
std::int64_t max_robot_cost(const game::Arena& arena, const game::GameGraph& g);

/// Checks the input of an explicit regret engine (game present, costs ≥ 1).
void check_input(const RegretInput& input, const char* engine);

}  // namespace quasar::synth::regret_detail
