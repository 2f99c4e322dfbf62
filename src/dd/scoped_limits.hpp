// quasar::dd — a manager's node limit and deadline for the length of a scope.
#pragma once

#include <cstdint>

#include "common/limits.hpp"
#include "dd/dd.hpp"

namespace quasar::dd {

/// Sets the limits a caller asked for (0 / an unset deadline = none) and removes exactly
/// those again on every exit, so an engine's limits never outlive its solve.
class ScopedLimits {
 public:
  ScopedLimits(Manager& m, std::uint64_t node_limit, const Deadline& deadline) : m_(m) {
    if (node_limit != 0) {
      m_.set_node_limit(node_limit);
      node_ = true;
    }
    if (deadline.is_set()) {
      m_.set_deadline(deadline);
      deadline_ = true;
    }
  }
  ~ScopedLimits() {
    if (node_) m_.set_node_limit(0);
    if (deadline_) m_.set_deadline(Deadline{});
  }
  ScopedLimits(const ScopedLimits&) = delete;
  ScopedLimits& operator=(const ScopedLimits&) = delete;

 private:
  Manager& m_;
  bool node_ = false, deadline_ = false;
};

}  // namespace quasar::dd
