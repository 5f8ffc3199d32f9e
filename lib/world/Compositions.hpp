// Enumerating the ways k robots fall into roles (the views of the population world, the readings of
// misperception, the mean-field limit's multinomial views), without recursion.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mrsc {

// Visits every vector v with 0 <= v[i] <= cap[i] and sum v = total (in lexicographic order).
template <class Visit>
inline void for_each_composition(const std::vector<std::uint32_t>& cap, std::uint32_t total, Visit&& visit) {
  const std::size_t R = cap.size();
  std::vector<std::uint32_t> suffix(R + 1, 0);  // room in roles i..R-1
  for (std::size_t i = R; i-- > 0;) suffix[i] = suffix[i + 1] + cap[i];
  if (suffix[0] < total) return;
  std::vector<std::uint32_t> v(R, 0);
  // Explicit stack: position i holds v[i]; no recursion (R is at most 64, but keep it flat).
  std::vector<std::uint32_t> left(R + 1, 0);
  left[0] = total;
  std::size_t i = 0;
  // v[i] starts at the least value that still lets the rest fill up.
  auto least = [&](std::size_t j) { return left[j] > suffix[j + 1] ? left[j] - suffix[j + 1] : 0u; };
  if (R == 0) return;
  v[0] = least(0);
  for (;;) {
    if (i + 1 == R) {
      v[i] = left[i];
      visit(v);
      // Backtrack to the last position that can grow.
      for (;;) {
        if (i == 0) return;
        --i;
        if (v[i] < std::min(cap[i], left[i])) {
          ++v[i];
          break;
        }
      }
    }
    left[i + 1] = left[i] - v[i];
    ++i;
    v[i] = least(i);
  }
}

}  // namespace mrsc
