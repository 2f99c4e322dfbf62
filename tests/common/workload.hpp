// The one workload knob of the heavy tests: the sanitizer build (ASan+UBSan, about 10x slower)
// runs a smaller workload of the same test, and a few release-only tests are not compiled
// there at all (docs/testing.md lists both). CMake defines QUASAR_SANITIZE in a sanitized
// build (the asan preset); the compilers' own macros cover a sanitized build made by hand.
#pragma once

#if defined(QUASAR_SANITIZE) || defined(__SANITIZE_ADDRESS__)
#define QUASAR_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QUASAR_TEST_SANITIZED 1
#endif
#endif
#ifndef QUASAR_TEST_SANITIZED
#define QUASAR_TEST_SANITIZED 0
#endif

namespace quasar::test {

inline constexpr bool kSanitized = QUASAR_TEST_SANITIZED != 0;

/// `release` in the release build, `sanitized` under the sanitizers.
constexpr int workload(int release, int sanitized) {
  return kSanitized ? sanitized : release;
}

}  // namespace quasar::test
