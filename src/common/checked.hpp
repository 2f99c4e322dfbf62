// Checked cost arithmetic. Costs and values are 64-bit integers with INT64_MAX as +infinity
// (dd::kInf); a finite sum must never wrap around or silently become infinity.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "common/error.hpp"

namespace quasar {

inline constexpr std::int64_t kInfCost = std::numeric_limits<std::int64_t>::max();
/// A finite sum too large to represent. Engines saturate at it (a choice that overflows is
/// never better than one that does not) and report an overflow if a final value holds it.
inline constexpr std::int64_t kOverflowCost = kInfCost - 1;

/// a + b for a, b >= 0: infinity absorbs, a finite sum >= kOverflowCost saturates there.
inline std::int64_t add_saturating(std::int64_t a, std::int64_t b) noexcept {
  if (a == kInfCost || b == kInfCost) return kInfCost;
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r) || r >= kOverflowCost) return kOverflowCost;
  return r;
}

/// a + b: infinity absorbs; a finite sum that does not fit (or would read as infinity) is
/// Error(input) "<what> overflows …".
inline std::int64_t add_checked(std::int64_t a, std::int64_t b, const std::string& what) {
  if (a == kInfCost || b == kInfCost) return kInfCost;
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r) || r >= kOverflowCost)
    throw Error(ErrorKind::input, what + " overflows 64-bit integers (" + std::to_string(a) +
                                      " + " + std::to_string(b) + ")");
  return r;
}

/// a + b: infinity absorbs; a finite sum that wraps or would read as infinity throws
/// Error(kind, message) (for the checkers, which share no value code with the engines, and
/// the regret engines).
inline std::int64_t add_exact(std::int64_t a, std::int64_t b, ErrorKind kind, const char* message) {
  if (a == kInfCost || b == kInfCost) return kInfCost;
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r) || r == kInfCost) throw Error(kind, message);
  return r;
}

/// "inf" for infinity, else the number: how every text output writes a value.
inline std::string value_text(std::int64_t v) {
  return v == kInfCost ? std::string("inf") : std::to_string(v);
}

/// The error an engine reports when a value saturated at kOverflowCost.
inline Error value_overflow_error(const std::string& engine) {
  return Error(ErrorKind::input,
               engine +
                   ": the value overflows 64-bit integers (the action costs along a play "
                   "add up to more than 9223372036854775805); lower the costs (e.g. --weight "
                   "or the domain's (increase (total-cost) …) amounts)");
}

}  // namespace quasar
