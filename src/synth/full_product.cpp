// Full product S × Z (see full_product.hpp).
#include "synth/full_product.hpp"

#include <limits>
#include <memory>

#include "common/error.hpp"

namespace quasar::synth {

game::ProductGame full_product(const game::ExplicitGame& game, const game::DfaView& dfa,
                               const Deadline& deadline) {
  const auto& g = game.graph;
  const std::uint32_t ns = g.num_states(), nz = dfa.num_states;
  if (!dfa.step || dfa.accepting.size() != nz)
    throw Error(ErrorKind::usage, "full_product: incomplete DFA view");
  const std::uint64_t n = std::uint64_t(ns) * nz;
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw Error(ErrorKind::memory_limit,
                "full product too large (" + std::to_string(n) + " states)");
  // DFA successor of z on the label of game state t, computed once per (t, z).
  std::vector<std::uint32_t> next(n);
  const game::DfaStepper stepper(dfa, "full_product");
  for (std::uint32_t t = 0; t < ns; ++t) {
    if ((t & 0xff) == 0) deadline.check("product");
    const std::span<const bool> letter = stepper.letter(game.values(t));
    for (std::uint32_t z = 0; z < nz; ++z) next[std::size_t(t) * nz + z] = dfa.step(z, letter);
  }
  game::ProductGame product;
  auto& out = product.graph;
  out.initial = g.initial * nz + dfa.initial;
  out.choice_begin.reserve(n + 1);
  out.choice_begin.push_back(0);
  out.resp_begin.push_back(0);
  product.game_state.resize(n);
  product.dfa_state.resize(n);
  product.accepting.resize(n);
  for (std::uint32_t s = 0; s < ns; ++s) {
    if ((s & 0xff) == 0) deadline.check("product");
    for (std::uint32_t z = 0; z < nz; ++z) {
      const std::size_t p = std::size_t(s) * nz + z;
      product.game_state[p] = s;
      product.dfa_state[p] = z;
      product.accepting[p] = dfa.accepting[z];
      if (!dfa.accepting[z]) {
        for (std::uint32_t c = g.choice_begin[s]; c < g.choice_begin[s + 1]; ++c) {
          out.choice_op.push_back(g.choice_op[c]);
          out.choice_cost.push_back(g.choice_cost[c]);
          for (std::uint32_t r = g.resp_begin[c]; r < g.resp_begin[c + 1]; ++r) {
            const std::uint32_t t = g.resp_target[r];
            out.resp_target.push_back(t * nz + next[std::size_t(t) * nz + z]);
            out.resp_op.push_back(g.resp_op[r]);
          }
          out.resp_begin.push_back(std::uint32_t(out.resp_target.size()));
        }
      }
      out.choice_begin.push_back(std::uint32_t(out.choice_op.size()));
    }
  }
  return product;
}

}  // namespace quasar::synth
