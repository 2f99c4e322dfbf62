// Resource limits shared by long-running library operations: a wall-clock deadline that
// loops poll cheaply, and a progress sink the CLI renders on stderr.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

#include "common/error.hpp"

namespace quasar {

/// A point in time after which work stops with Error(ErrorKind::time_limit).
/// Default-constructed = no deadline. Copyable, no shared state.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}
  static Deadline after_seconds(double s) {
    return Deadline(Clock::now() +
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)));
  }
  bool is_set() const noexcept { return set_; }
  bool expired() const noexcept { return set_ && Clock::now() >= at_; }
  /// Throws Error(time_limit) naming `what` if the deadline has passed.
  void check(std::string_view what) const {
    if (expired())
      throw Error(ErrorKind::time_limit, "time limit reached during " + std::string(what));
  }

 private:
  Clock::time_point at_{};
  bool set_ = false;
};

/// Progress reports from library code. The default implementation ignores everything.
class Progress {
 public:
  virtual ~Progress() = default;
  /// A named phase starts (e.g. "explore", "value iteration").
  virtual void phase(std::string_view /*name*/) {}
  /// Work within the current phase: `done` units of `total` (total 0 = unknown).
  virtual void step(std::uint64_t /*done*/, std::uint64_t /*total*/) {}
};

}  // namespace quasar
