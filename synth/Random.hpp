// The synthesis methods' random numbers: xoshiro256** from lib/montecarlo with our own uniform draws
// (std:: distributions differ between standard libraries), so a seed gives the same run everywhere.
#pragma once

#include "mrsc/montecarlo/Random.hpp"

#include <cstdint>

namespace mrsc::synth {

class Rng {
public:
  explicit Rng(std::uint64_t seed) : g_(mc::mix64(seed ^ 0x510E527FADE682D1ULL)) {}
  // Uniform on {0, ..., n - 1}, n >= 1.
  int below(int n) { return static_cast<int>(g_.below(static_cast<std::uint32_t>(n))); }
  // Uniform on [0, 1).
  double uniform01() { return g_.uniform01(); }
  // A probability k / 10^digits with k uniform on {1, ..., 10^digits}: uniform on (0, 1] at that grain,
  // the chromosome values of Section 4.2.5.2.
  long grain(long steps) { return 1 + static_cast<long>(g_.below(static_cast<std::uint32_t>(steps))); }

private:
  mc::Xoshiro256 g_;
};

}  // namespace mrsc::synth
