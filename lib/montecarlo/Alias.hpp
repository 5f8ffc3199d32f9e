// Walker/Vose alias tables and their draw: O(1) samples of a fixed discrete distribution from one
// 64-bit random word, without a data-dependent branch (the Monte Carlo engine's only sampler).
#pragma once

#include "mrsc/montecarlo/Random.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace mrsc::mc {

// One cell of a table of K cells: the word's product with K picks the cell (high 64 bits) and a
// fraction (low 64 bits); the cell gives `own` when the fraction is below `threshold`, else `alias`.
struct AliasCell {  // `own` then `alias`, adjacent (draw() reads them as one word)
  std::uint64_t threshold = ~std::uint64_t{0};
  std::int32_t own = -1;
  std::int32_t alias = -1;  // equal to `own` in a cell that keeps its value whatever the fraction
};
static_assert(offsetof(AliasCell, alias) == offsetof(AliasCell, own) + 4, "draw() reads own and alias as one word");

// Vose's alias method: appends the cells of an O(1) sampler of `values` with `weights` to `out`.
// Weights need not sum to 1; zero weights are never drawn.
void build_alias(const std::vector<double>& weights, const std::vector<std::int32_t>& values, std::vector<AliasCell>& out);

__extension__ using AliasWide = unsigned __int128;  // the word times the cell count

// One draw from the `count` cells at `cells`. A table of one cell is a certain outcome: no draw, so
// deterministic steps leave the random stream alone (docs/semantics.md, "Monte Carlo draws").
inline std::int32_t draw(Xoshiro256& rng, const AliasCell* cells, std::uint32_t count) {
  if (count == 1) return cells[0].own;
  std::uint64_t high, low;  // of the word times count
#if defined(__x86_64__)
  // One mulq; GCC spills the halves of the __int128 product to the stack in the folded loop.
  asm("mulq %3" : "=a"(low), "=d"(high) : "a"(rng.next()), "rm"(static_cast<std::uint64_t>(count)) : "cc");
#else
  const AliasWide x = static_cast<AliasWide>(rng.next()) * count;
  high = static_cast<std::uint64_t>(x >> 64);
  low = static_cast<std::uint64_t>(x);
#endif
  const AliasCell& cell = cells[high];
  // own and alias as one word, the choice a shift by 0 or 32: no branch on the random fraction,
  // which a branch predictor cannot learn.
  std::uint64_t pair;
  std::memcpy(&pair, &cell.own, sizeof pair);
  // On a little-endian machine `own` is the low half of the word, on a big-endian one the high half.
  const bool take_alias = low >= cell.threshold;
  const unsigned shift = static_cast<unsigned>(std::endian::native == std::endian::little ? take_alias : !take_alias) << 5;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(pair >> shift));
}

}  // namespace mrsc::mc
