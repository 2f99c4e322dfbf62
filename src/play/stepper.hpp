// Internal to quasar_play: stepping the product of an explicit game with a DFA view.
#pragma once

#include <cstdint>

#include "game/explicit_game.hpp"

namespace quasar::play::detail {

/// DFA successor when moving to game state s.
class Stepper {
 public:
  Stepper(const game::ExplicitGame& g, const game::DfaView& d) : g_(g), d_(d, "play") {}
  std::uint32_t step(std::uint32_t z, std::uint32_t s) { return d_.step(z, g_.values(s)); }
  bool accepting(std::uint32_t z) const { return d_.dfa().accepting.at(z) != 0; }

 private:
  const game::ExplicitGame& g_;
  game::DfaStepper d_;
};

}  // namespace quasar::play::detail
