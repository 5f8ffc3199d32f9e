// How many random cases a property test draws: all of them in the release tree, a quarter (at least
// 5) in the sanitizer tree, whose run looks for memory errors and undefined behaviour on the same paths.
#pragma once

#include <algorithm>

namespace mrsc::test {

// MRSC_SANITIZED_TESTS is defined for the tests of a -DMRSC_SANITIZE=ON tree (tests/CMakeLists.txt).
// The release tree of make test runs every case; only the count of random models changes, never
// what is checked on each.
constexpr int random_cases(int n) {
#ifdef MRSC_SANITIZED_TESTS
  return std::max(n / 4, std::min(n, 5));
#else
  return n;
#endif
}

// True in the sanitizer tree: for the few tests whose one big case would take most of that tree's
// run, and which take a smaller case of the same kind there (each says which and why).
#ifdef MRSC_SANITIZED_TESTS
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif

// A test's "at least this many of the n cases exercised X" threshold, scaled as the cases are.
constexpr int scaled_threshold(int threshold, int n) {
  return std::max(1, threshold * random_cases(n) / n);
}

}  // namespace mrsc::test
