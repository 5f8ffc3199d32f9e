// Builds Walker/Vose alias tables (Alias.hpp): each cell's threshold is its kept share as a 64-bit
// fraction, so a draw compares integers only.
#include "mrsc/montecarlo/Alias.hpp"

#include <cstddef>

namespace mrsc::mc {

void build_alias(const std::vector<double>& weights, const std::vector<std::int32_t>& values, std::vector<AliasCell>& out) {
  const std::size_t k = weights.size();
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<double> scaled(k);
  std::vector<std::size_t> small, large;
  for (std::size_t i = 0; i < k; ++i) {
    scaled[i] = weights[i] * static_cast<double>(k) / total;
    (scaled[i] < 1.0 ? small : large).push_back(i);
  }
  const std::size_t base = out.size();
  out.resize(base + k);
  for (std::size_t i = 0; i < k; ++i) out[base + i] = {~std::uint64_t{0}, values[i], values[i]};
  while (!small.empty() && !large.empty()) {
    const std::size_t l = small.back();
    small.pop_back();
    const std::size_t g = large.back();
    large.pop_back();
    // scaled[l] < 1, so scaled[l] * 2^64 < 2^64 is exact in a double and fits the word.
    // (Rounding can leave a remainder a hair below 0: such a cell never keeps its own value.)
    out[base + l] = {scaled[l] > 0.0 ? static_cast<std::uint64_t>(scaled[l] * 0x1.0p64) : 0, values[l], values[g]};
    scaled[g] = (scaled[g] + scaled[l]) - 1.0;
    (scaled[g] < 1.0 ? small : large).push_back(g);
  }
  // What is left is 1 up to rounding: those cells keep their own value.
}

}  // namespace mrsc::mc
