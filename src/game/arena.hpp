// quasar::game::Arena — the robot-vs-human game over a finite-domain task: who owns which
// operator, the turn model, the human-intervention bound and the labelling.
//
// Contract for the synth module (explicit and symbolic engines); the game module owns this
// header and may add to it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pddl/task.hpp"

namespace quasar::game {

enum class TurnModel {
  /// Robot action s -> t, then the human passes or applies one human operator whose
  /// precondition holds in s and in t; its effects apply to t. (Default; the reference's.)
  reactive,
  /// As reactive, but the human precondition is checked in t only.
  sequential,
  /// Robot acts alone, or (while k > 0) the human acts alone instead and k decrements.
  /// The reference's bounded qualitative games.
  alternating,
};

/// An atomic proposition of the task resolved to a fact of the task: var == value.
struct Proposition {
  std::string name;  ///< as written in the formula (or an alias)
  std::uint32_t var = 0;
  std::uint32_t value = 0;
};

struct Arena {
  pddl::Task task;
  std::vector<std::uint32_t> robot_ops;  ///< indices into task.operators
  std::vector<std::uint32_t> human_ops;  ///< indices into task.operators
  TurnModel turns = TurnModel::reactive;
  /// Human-intervention bound K: a counter in the state, decremented by every human move;
  /// no bound when empty (alternating requires one).
  std::optional<std::uint32_t> human_bound;
};

}  // namespace quasar::game
