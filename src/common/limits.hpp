// Resource limits shared by long-running library operations: a wall-clock deadline that
// loops poll cheaply, and a progress sink the CLI renders on stderr.
#pragma once

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace quasar {

/// Time limits above this many seconds (about 31.7 years) mean "no practical limit": they
/// are clamped here, so that no clock arithmetic overflows (1e19 s in nanoseconds does).
inline constexpr double kMaxTimeoutSeconds = 1e9;

/// The one reading of a time limit, for every subcommand and the Python module: a finite
/// number of seconds > 0; values above kMaxTimeoutSeconds are clamped to it. NaN,
/// infinity, zero and negative values are Error(usage) naming `what` (e.g. "--timeout").
inline double checked_timeout(double seconds, std::string_view what) {
  if (std::isnan(seconds) || std::isinf(seconds) || seconds <= 0)
    throw Error(ErrorKind::usage, std::string(what) +
                                      " must be a finite number of seconds > 0 (values above " +
                                      "1e9 mean no practical limit)");
  return seconds > kMaxTimeoutSeconds ? kMaxTimeoutSeconds : seconds;
}

/// checked_timeout of a decimal number written in `text` (the whole text; "1e10", "0.5").
inline double parse_timeout(const std::string& text, std::string_view what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    throw Error(ErrorKind::usage,
                std::string(what) + " must be a number of seconds, got '" + text + "'");
  // strtod reads "1e400" as HUGE_VAL with ERANGE: a huge limit, clamped like 1e10 (the
  // text "inf" is infinity without ERANGE, and rejected).
  if (errno == ERANGE && v > 1) return kMaxTimeoutSeconds;
  return checked_timeout(v, what);
}

/// A point in time after which work stops with Error(ErrorKind::time_limit).
/// Default-constructed = no deadline. Copyable, no shared state.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}
  /// `s` is clamped to [0, kMaxTimeoutSeconds] (NaN reads as 0) so the sum cannot overflow.
  static Deadline after_seconds(double s) {
    if (!(s > 0)) s = 0;
    if (s > kMaxTimeoutSeconds) s = kMaxTimeoutSeconds;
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
