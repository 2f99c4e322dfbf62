// quasar::synth symbolic engines — min-max, cooperative and qualitative synthesis on the
// symbolic game (game::SymbolicGame: BDD relations, ADD values), with the transition
// relation monolithic (one relation per distinct cost) or partitioned (one per robot
// operator).
//
// Algorithms:
//  * value_iteration (default): the paper's ADD value iteration (REFERENCE-SEMANTICS.md
//    §5.1), synchronous, W_0 = 0 on accepting states, inf elsewhere;
//    W_{k+1} = min(W_k, min_a (c(a) + max_h W_k(succ))) (coop: min_h); stops at the first k
//    with W_k = W_{k-1}; iterations() = k. For the qualitative objective: the BDD
//    attractor Win_{j+1} = Win_j ∪ CPre(Win_j) of §2.6, which stops as soon as the initial
//    state is winning or at the fixpoint; iterations() = the layer at which it stopped.
//  * cost_layered: W_{≤v} = Acc ∪ ⋃_c CPre_c(W_{≤v-c}) for v = 0, 1, 2, … (a Dijkstra-like
//    attractor on BDDs; costs are integers ≥ 1), run to the fixpoint (no change for c_max
//    consecutive layers), so value() is exact at every state. Only the values v = p + c
//    (p a value at which some L changed, c a relation's cost) are computed — the others
//    cannot change — so the work grows with the number of distinct values, not with the
//    costs' size (stats "layers_computed"). It does not know the VI iteration count:
//    iterations() is its own number of layers (the last v, the last change plus c_max). With
//    the qualitative objective it is the attractor above.
//
// Relations: framed by default (game::RelationForm; the pre-images quantify only the bits an
// operator writes, the human's response composed per robot write set), or the full
// original relations (`relations = full`), kept as the cross-check; both give identical
// values, iteration counts and strategies.
//
// Strategies: optimal_ops(s, z) = every robot operator a enabled at s with
// c(a) + max_h W*(succ) = W*(s, z) (coop: min_h; qualitative: attractor ranks with unit
// costs, so a leads strictly closer to the target), ascending operator index — the first is
// the deterministic choice (lowest operator index).
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "common/limits.hpp"
#include "game/arena.hpp"
#include "game/symbolic_game.hpp"
#include "ltlf/dfa.hpp"
#include "synth/solution.hpp"

namespace quasar::synth {

enum class SymbolicAlgorithm { value_iteration, cost_layered };

/// The product states the engine works on (names: common/settings.hpp). Values of
/// reachable product states are the same on both; iteration counts (and the states value()
/// knows) may differ. reachable: the reachable product from (s0, z0), accepting states not
/// expanded — what the explicit engine builds. full: every reachable game state × every
/// DFA state, accepting = those with an accepting DFA state — what the reference's
/// iteration counts refer to (docs/semantics.md §5).
using ProductDomain = settings::ProductDomain;

struct SymbolicOptions {
  Objective objective = Objective::minmax;
  TrMode tr = TrMode::partitioned;
  SymbolicAlgorithm algorithm = SymbolicAlgorithm::value_iteration;
  ProductDomain domain = ProductDomain::reachable;
  game::RelationForm relations = game::RelationForm::framed;
  game::HumanParts human_parts = game::HumanParts::automatic;         ///< framed form only
  game::StateOrder order = game::StateOrder::automatic;               ///< state-bit variable order
  game::HumanRestrict human_restrict = game::HumanRestrict::conjoin;  ///< framed form only
  Deadline deadline{};           ///< -> Error(time_limit) from the kernel or the loops
  std::uint64_t node_limit = 0;  ///< 0 = leave the manager's limit alone; -> Error(node_limit)
  Progress* progress = nullptr;  ///< optional
};

/// Solves arena × dfa symbolically in dfa.manager() (which must outlive the Solution).
/// props: the fact of every DFA proposition, matched by name to dfa.propositions().
/// Kernel errors (deadline, node limit) propagate as quasar::Error; the limits set from
/// `options` are removed again before returning or throwing.
std::unique_ptr<Solution> solve_symbolic(const game::Arena& arena, const ltlf::Dfa& dfa,
                                         std::span<const game::Proposition> props,
                                         const SymbolicOptions& options = {});

const char* to_string(SymbolicAlgorithm a);

}  // namespace quasar::synth
