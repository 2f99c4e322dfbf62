// quasar::synth::full_product — the product over EVERY pair (s, z) of a reachable game state
// and a DFA state, as the reference's value iteration ranges over it
// (REFERENCE-SEMANTICS.md §5.1: "P = the set of (s, z) with s a reachable TS state").
//
// Values at reachable product states are the same as on game::build_product's reachable
// product, but the iteration count (the first k with W_k = W_{k-1} over the whole of P)
// can be larger when an unreachable pair converges later (measured: the arch2 min-max
// test, 3 on P vs 2 on the reachable product). The explicit VI therefore runs on this.
// Product state p = s * num_dfa_states + z; the initial state is (game initial, DFA initial);
// accepting states (z accepting) have no choices.
#pragma once

#include "common/limits.hpp"
#include "game/explicit_game.hpp"

namespace quasar::synth {

game::ProductGame full_product(const game::ExplicitGame& game, const game::DfaView& dfa,
                               const Deadline& deadline = {});

}  // namespace quasar::synth
