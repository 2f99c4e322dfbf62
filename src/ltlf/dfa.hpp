// quasar::ltlf::Dfa — a complete deterministic finite automaton whose edges are labelled
// by BDD guards over the atomic propositions (one kernel variable per proposition).
//
// Contract for the game and synth modules; the ltlf module owns this header and may add to
// it. Invariants: states are 0..num_states()-1; for every state the guards of its edges are
// pairwise disjoint and their disjunction is true (complete and deterministic); there is at
// most one edge per (state, target) pair.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dd/dd.hpp"

namespace quasar::ltlf {

struct DfaEdge {
  std::uint32_t target = 0;
  dd::Bdd guard;
};

class Dfa {
 public:
  Dfa() = default;
  Dfa(dd::Manager& mgr, std::vector<std::string> propositions, std::vector<dd::Var> prop_vars);

  dd::Manager& manager() const { return *mgr_; }
  std::uint32_t num_states() const { return static_cast<std::uint32_t>(edges_.size()); }
  std::uint32_t initial() const { return initial_; }
  bool accepting(std::uint32_t state) const { return accepting_.at(state) != 0; }
  /// Atomic propositions in a fixed order; prop_vars()[i] is the kernel variable of
  /// propositions()[i].
  const std::vector<std::string>& propositions() const { return propositions_; }
  const std::vector<dd::Var>& prop_vars() const { return prop_vars_; }
  const std::vector<DfaEdge>& edges(std::uint32_t state) const { return edges_.at(state); }
  std::size_t num_edges() const;

  /// Successor under a letter: label[i] = truth value of propositions()[i].
  std::uint32_t successor(std::uint32_t state, std::span<const bool> label) const;

  // Construction (used by the translators).
  std::uint32_t add_state(bool accepting);
  void set_initial(std::uint32_t s) { initial_ = s; }
  void set_accepting(std::uint32_t s, bool acc) { accepting_.at(s) = acc ? 1 : 0; }
  /// Adds guard to the edge state -> target (OR-ing into an existing one).
  void add_edge(std::uint32_t state, std::uint32_t target, const dd::Bdd& guard);

 private:
  dd::Manager* mgr_ = nullptr;
  std::vector<std::string> propositions_;
  std::vector<dd::Var> prop_vars_;
  std::uint32_t initial_ = 0;
  std::vector<std::uint8_t> accepting_;
  std::vector<std::vector<DfaEdge>> edges_;
};

}  // namespace quasar::ltlf
