// quasar::game compact explicit game — the reachable game of an arena without one stored
// list of human responses per robot choice.
//
// Why: in the franka worlds every robot choice (s, a) is answered by the human's moves
// from its post-robot state t, and many choices lead to the same t (e.g. every transfer
// of the held box to a location ends in "holding at l"); varying_locs/p09 has 61 M
// (choice, response) pairs but only 17 M distinct (t, human move) pairs. So the human's
// successors are stored once per BASE state b — H(b) = [human_begin[b], human_end[b]),
// every human operator applicable at b applied to b (k decremented under a bound) — and a
// robot choice c names its pass target t = target[c] and its base: t (reactive,
// sequential) or its own state (alternating: the human acts instead of the robot, on s).
// Reactive turns also need the human operator to hold in s (game::explore); the few
// positions of H(t) whose operator does not hold in s are listed per choice as
// exclusions (typically a box the robot has just put into the human region, or a spot it
// has just vacated).
//
// The responses of choice c are therefore exactly game::explore's: the pass t, then
// H(base(c)) minus the excluded positions, in the same order. A state may be interned only
// because it is an excluded target; such states are not reachable (reachable[s] = 0), have
// no choices and no human list, and are not game states of the arena's game.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "game/arena.hpp"
#include "game/explicit_game.hpp"

namespace quasar::game {

namespace detail {
struct Layout;
class StateStore;
}  // namespace detail

class CompactGame {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  CompactGame();
  ~CompactGame();
  CompactGame(CompactGame&&) noexcept;
  CompactGame& operator=(CompactGame&&) noexcept;

  TurnModel turns = TurnModel::reactive;
  std::uint32_t initial = 0;
  std::uint32_t num_vars = 0;
  std::uint64_t num_reachable = 0;

  // Per interned state (ids in interning order; size num_ids()).
  std::vector<std::uint8_t> reachable;
  std::vector<std::uint32_t> state_values;              ///< num_vars values per id
  std::vector<std::uint32_t> choice_begin, choice_end;  ///< robot choices of the state
  std::vector<std::uint32_t> human_begin, human_end;    ///< H(id) (kNone = not computed)

  // Per robot choice (in the order the states were expanded).
  std::vector<std::uint32_t> choice_op;  ///< index into task.operators
  std::vector<std::int64_t> choice_cost;
  std::vector<std::uint32_t> choice_state;  ///< the state the choice is made at
  std::vector<std::uint32_t> target;        ///< the pass response (robot's successor)
  std::vector<std::uint32_t> excl_begin;    ///< size num_choices()+1
  std::vector<std::uint32_t> excl_pos;      ///< excluded positions, relative to H(base)

  // Human successors, shared by every choice with the same base: target and operator.
  std::vector<std::uint32_t> human_target;
  std::vector<std::uint32_t> human_op;

  std::uint32_t num_ids() const { return std::uint32_t(reachable.size()); }
  std::uint32_t num_choices() const { return std::uint32_t(choice_op.size()); }
  std::uint32_t base(std::uint32_t c) const {
    return turns == TurnModel::alternating ? choice_state[c] : target[c];
  }
  std::span<const std::uint32_t> human(std::uint32_t base_state) const {
    return {human_target.data() + human_begin[base_state],
            human_target.data() + human_end[base_state]};
  }
  std::span<const std::uint32_t> exclusions(std::uint32_t c) const {
    return {excl_pos.data() + excl_begin[c], excl_pos.data() + excl_begin[c + 1]};
  }
  std::span<const std::uint32_t> values(std::uint32_t id) const {
    return {state_values.data() + std::size_t(id) * num_vars, num_vars};
  }
  /// Responses of choice c as game::explore counts them (pass + non-excluded human moves).
  std::uint64_t num_responses(std::uint32_t c) const;
  /// Σ over choices of num_responses: game::GameGraph::num_edges of the same game.
  std::uint64_t num_edges() const;
  /// The edge count as the reference reports it (game::reference_edges of the same game).
  std::uint64_t reference_edges() const;
  /// Id of a state given by its variable values (kNone if never interned).
  std::uint32_t find(std::span<const std::uint32_t> values) const;
  /// Bytes held by the arrays above and the state index.
  std::uint64_t memory_bytes() const;

 private:
  friend CompactGame build_compact_game(const Arena& arena, const ExploreOptions& options);
  std::unique_ptr<detail::Layout> layout_;
  std::unique_ptr<detail::StateStore> store_;
};

/// Forward exploration of the arena's game (the same reachable states as explore()).
/// Honours options.deadline and options.max_states (Error(memory_limit)).
CompactGame build_compact_game(const Arena& arena, const ExploreOptions& options = {});

}  // namespace quasar::game
