// quasar::synth compact explicit engine — the explicit engine's value iteration and
// attractor (explicit.hpp: same W_k sequence, same iterations(), same optimal operators)
// on a game::CompactGame, with the product with the DFA never materialized.
//
// Per product state p = (s, z) the engine keeps W(p); per (base b, z) it caches
// M(b, z) = max (min-max; cooperative: min) over y ∈ H(b) of W(y, δ(z, L(y))), so that a
// robot choice without exclusions is evaluated as cost + max(W(t, δ(z, L(t))), M(b, z)),
// and a choice with exclusions by scanning H(b). A sweep re-evaluates only the product
// states with a changed successor, found through two reverse arrays (choices by pass
// target; bases by human successor). Memory: the compact game plus 8 bytes per (human
// successor) for the reverse array and ~18 bytes per product state.
//
// The qualitative game is min-max value iteration with every cost 1 (W = the attractor
// layer), stopped at the first layer that contains the initial state (§2.6); values are
// reported as 0 / kInf.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/limits.hpp"
#include "game/compact_game.hpp"
#include "game/explicit_game.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

struct CompactOptions {
  /// Iterate over every (reachable game state, DFA state) pair (the reference's §5.1 set,
  /// as full_product) — or only over the product states reachable from the initial one.
  bool full_product = true;
  Deadline deadline;
  Progress* progress = nullptr;  ///< not owned; may be null
};

class CompactSolution : public Solution {
 public:
  Objective objective() const override { return objective_; }
  dd::Value initial_value() const override;
  std::uint32_t iterations() const override { return iterations_; }
  dd::Value value(std::span<const std::uint32_t> state, std::uint32_t dfa_state) const override;
  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                         std::uint32_t dfa_state) const override;
  EngineStats engine_stats() const override;

  const game::CompactGame& game() const { return *game_; }
  /// Value of (game state id, DFA state) (kInf outside the solved domain).
  dd::Value value_at(std::uint32_t id, std::uint32_t z) const;
  /// Optimal choices (indices into game().choice_op) at (id, z), ascending by operator.
  std::vector<std::uint32_t> optimal_choices(std::uint32_t id, std::uint32_t z) const;
  std::uint64_t num_product_states() const { return domain_states_; }

 private:
  friend std::unique_ptr<CompactSolution> solve_compact(
      std::shared_ptr<const game::CompactGame> game, const game::DfaView& dfa, Objective objective,
      const CompactOptions& options);
  CompactSolution() = default;
  struct Sweep;  // the value-iteration sweeps (compact.cpp)
  /// label_ and step_ from the DFA's propositions.
  void build_labels(const game::DfaView& dfa);
  /// Per product state (id * nz + z): solved (full product, or reachable from the initial
  /// state); counts domain_states_.
  std::vector<std::uint8_t> solved_domain(const game::DfaView& dfa, const CompactOptions& options);
  dd::Value q_value(std::uint32_t c, std::uint32_t z) const;
  std::uint32_t next_z(std::uint32_t y, std::uint32_t z) const {
    return step_[std::size_t(label_[y]) * nz_ + z];
  }

  std::shared_ptr<const game::CompactGame> game_;
  Objective objective_ = Objective::minmax;
  std::uint32_t nz_ = 0, z0_ = 0;
  std::vector<std::uint8_t> accepting_;  ///< per DFA state
  std::vector<std::uint32_t> label_;     ///< label id per game state id
  std::vector<std::uint32_t> step_;      ///< DFA successor per (label id, z)
  std::vector<dd::Value> w_;             ///< per (id, z); qualitative: the attractor layer
  std::vector<std::uint32_t> best_;      ///< zero-cost games: the choice that set w_
  std::uint32_t iterations_ = 0;
  std::uint64_t domain_states_ = 0, memory_bytes_ = 0;
};

/// Solves the product of `game` with `dfa`. Throws Error(time_limit) on the deadline,
/// Error(usage) on negative costs.
std::unique_ptr<CompactSolution> solve_compact(std::shared_ptr<const game::CompactGame> game,
                                               const game::DfaView& dfa, Objective objective,
                                               const CompactOptions& options = {});

}  // namespace quasar::synth
