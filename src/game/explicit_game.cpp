// The primitives every reader of an explicit game shares: state lookup by values and
// "label a state, step the DFA" (explicit_game.hpp).
#include "game/explicit_game.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace quasar::game {

std::uint64_t StateIndex::hash(std::span<const std::uint32_t> values) {
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (std::uint32_t v : values) {
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return h;
}

StateIndex::StateIndex(const ExplicitGame& game) : game_(game) {
  const std::uint32_t n = game.graph.num_states();
  by_hash_.reserve(n);
  for (std::uint32_t s = 0; s < n; ++s) by_hash_.emplace(hash(game.values(s)), s);
}

std::int64_t StateIndex::find(std::span<const std::uint32_t> values) const {
  if (values.size() != game_.num_vars) return -1;
  auto [first, last] = by_hash_.equal_range(hash(values));
  for (auto it = first; it != last; ++it) {
    const auto v = game_.values(it->second);
    if (std::equal(values.begin(), values.end(), v.begin())) return it->second;
  }
  return -1;
}

DfaStepper::DfaStepper(const DfaView& dfa, const char* who) : dfa_(dfa) {
  if (!dfa.step) throw Error(ErrorKind::usage, std::string(who) + ": incomplete DFA view");
  letter_ = std::make_unique<bool[]>(dfa.props.size() + 1);
}

std::span<const bool> DfaStepper::letter(std::span<const std::uint32_t> values) const {
  const auto& props = dfa_.props;
  for (std::size_t i = 0; i < props.size(); ++i) letter_[i] = holds(props[i], values);
  return {letter_.get(), props.size()};
}

}  // namespace quasar::game
