// quasar::game symmetry — interchangeable objects and a representative per orbit of states.
//
// Two objects of the same types are interchangeable when swapping their names maps the
// ground task onto itself: every atom to an atom (static atoms to static atoms), every
// finite-domain variable onto a variable value by value, every operator onto an operator
// of the same owner (robot / human / neither), the same cost, and the same preconditions
// and effects, and when the swap fixes every proposition the task reads (so an object the
// task names is never swapped). Such a swap is an automorphism of the game and of its
// labelling, so a state and its image have the same value under every objective, and an
// optimal operator at one maps to an optimal operator at the other. Swaps that pass
// generate, per class of pairwise interchangeable objects, the full symmetric group.
//
// The quotient: game::explore and build_compact_game (ExploreOptions::symmetry) replace
// every state they intern by canonicalize(state), a member of its orbit; the engines then
// solve the quotient, whose states are real states. canonicalize sorts each class's members
// by keys that the group preserves (what the state says about the member, with members of
// the classes abstracted), then refines with the other classes' members named, applying
// adjacent swaps; it is a function of the state and always returns a state of the orbit
// (sound whatever the keys), and on the franka-hri worlds the same state for the whole
// orbit (tested by exploring the real game: io::symmetry_check).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/limits.hpp"
#include "game/arena.hpp"

namespace quasar::game {

/// off: never; on / automatic: on the explicit engines for min-max, cooperative and
/// qualitative objectives when a class has two members (on warns where it cannot apply).
enum class SymmetryMode : std::uint8_t { off, on, automatic };
/// "off" | "on" | "auto"; Error(usage) naming --symmetry otherwise.
SymmetryMode parse_symmetry_mode(const std::string& s);
const char* symmetry_mode_name(SymmetryMode m);

/// The swap of two objects as it acts on the game: variables, their values and operators.
struct Transposition {
  std::uint32_t a = 0, b = 0;            ///< object indices (task.objects)
  std::vector<std::uint32_t> var_map;    ///< per game-state variable (counter: itself)
  std::vector<std::uint32_t> value_map;  ///< (value_base[v] + value of v) → value of var_map[v]
  std::vector<std::uint32_t> op_map;     ///< operator → operator
};

class Symmetry {
 public:
  /// Classes of interchangeable objects with at least two members (object indices, in
  /// the problem's order).
  const std::vector<std::vector<std::uint32_t>>& classes() const { return classes_; }
  /// The classes by object name.
  std::vector<std::vector<std::string>> class_names() const;
  bool trivial() const { return classes_.empty(); }
  std::uint32_t num_vars() const { return nv_; }

  /// Scratch buffers of canonicalize (one per thread).
  struct Scratch {
    std::vector<std::uint32_t> tmp;
    std::vector<std::vector<std::uint64_t>> keys;
  };
  /// Replaces `state` (game-state values, ExplicitGame::state_values layout) by its
  /// orbit's representative. Appends the transpositions applied, in order, to `swaps`
  /// when given: representative = t_n(…t_1(state)).
  void canonicalize(std::span<std::uint32_t> state, Scratch& scratch,
                    std::vector<std::uint32_t>* swaps = nullptr) const;
  /// Applies transpositions `swaps` in order to a state (as canonicalize did).
  void apply(std::span<const std::uint32_t> swaps, std::span<std::uint32_t> state,
             Scratch& scratch) const;
  /// The operator at the original state that corresponds to operator `op` at
  /// t_n(…t_1(state)): t_1(…t_n(op)).
  std::uint32_t op_back(std::uint32_t op, std::span<const std::uint32_t> swaps) const;

 private:
  friend Symmetry find_symmetry(const Arena&, std::span<const Proposition>, const Deadline&);
  struct Mention {
    std::uint32_t member;  ///< index into the class
    std::uint32_t pattern[2];
  };
  void apply_one(const Transposition& t, std::span<std::uint32_t> state,
                 std::vector<std::uint32_t>& tmp) const;
  bool sort_class(std::uint32_t c, std::uint32_t mode, std::span<std::uint32_t> state,
                  Scratch& scratch, std::vector<std::uint32_t>* swaps) const;

  std::uint32_t nv_ = 0;
  std::vector<std::vector<std::uint32_t>> classes_;
  std::vector<std::string> object_names_;
  std::vector<Transposition> swaps_;       ///< class c's adjacent swaps from first_swap_[c]
  std::vector<std::uint32_t> first_swap_;  ///< per class
  std::vector<std::uint32_t> value_base_;  ///< per var: offset of its values
  /// Per class c and (var, value) pair: the members of c the value names (or whose own
  /// variable it is), each with its pattern in mode 0 (every class abstracted) and mode 1
  /// (only c abstracted): mentions_[c][mention_begin_[c][pair] .. [pair + 1]).
  std::vector<std::vector<std::uint32_t>> mention_begin_;
  std::vector<std::vector<Mention>> mentions_;
};

namespace detail {
struct Layout;
}

/// canonicalize on packed keys (game::explore and build_compact_game; one per thread).
class PackedCanonizer {
 public:
  PackedCanonizer(const Symmetry& symmetry, const detail::Layout& layout);
  /// out := the representative of key's orbit (out may alias key); swaps as canonicalize.
  void canonicalize(const std::uint64_t* key, std::uint64_t* out,
                    std::vector<std::uint32_t>* swaps = nullptr);
  /// out := the transpositions `swaps` applied to key (out may alias key).
  void apply(std::span<const std::uint32_t> swaps, const std::uint64_t* key, std::uint64_t* out);

 private:
  const Symmetry& sym_;
  const detail::Layout& layout_;
  std::vector<std::uint32_t> values_;
  Symmetry::Scratch scratch_;
};

/// Finds the classes of interchangeable objects (see above) of the arena's task that fix
/// every proposition in `props` (the task's DFA reads them). Polls the deadline.
Symmetry find_symmetry(const Arena& arena, std::span<const Proposition> props,
                       const Deadline& deadline = {});

}  // namespace quasar::game
