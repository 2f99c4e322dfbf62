// The ltlf::Dfa adapter of the product (kept in its own translation unit so that code
// using only DfaView does not need the ltlf library at link time).
#include "common/error.hpp"
#include "game/explicit_game.hpp"
#include "ltlf/dfa.hpp"

namespace quasar::game {

DfaView dfa_view(const ltlf::Dfa& dfa, const pddl::Task& task, const AliasTable& aliases) {
  DfaView view;
  view.num_states = dfa.num_states();
  view.initial = dfa.initial();
  view.accepting.resize(view.num_states);
  for (std::uint32_t z = 0; z < view.num_states; ++z) view.accepting[z] = dfa.accepting(z) ? 1 : 0;
  for (const auto& name : dfa.propositions())
    view.props.push_back(resolve_proposition(task, name, aliases));
  // The view refers to `dfa`, which must outlive it.
  const ltlf::Dfa* d = &dfa;
  view.step = [d](std::uint32_t z, std::span<const bool> label) { return d->successor(z, label); };
  return view;
}

}  // namespace quasar::game
