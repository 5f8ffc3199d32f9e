// Walker/Vose alias tables and their draw: O(1) samples of a fixed discrete distribution from one
// 64-bit random word, without a data-dependent branch (the Monte Carlo engine's only sampler).
#pragma once

#include "mrsc/montecarlo/Random.hpp"

#include <cstdint>
#include <vector>

namespace mrsc::mc {

// One cell of a table of K cells: the word's product with K picks the cell (high 64 bits) and a
// fraction (low 64 bits); the cell gives `own` when the fraction is below `threshold`, else `alias`.
struct AliasCell {
  std::uint64_t threshold = ~std::uint64_t{0};
  std::int32_t own = -1;
  std::int32_t alias = -1;  // equal to `own` in a cell that keeps its value whatever the fraction
};

// Vose's alias method: appends the cells of an O(1) sampler of `values` with `weights` to `out`.
// Weights need not sum to 1; zero weights are never drawn.
void build_alias(const std::vector<double>& weights, const std::vector<std::int32_t>& values, std::vector<AliasCell>& out);

__extension__ using AliasWide = unsigned __int128;  // the word times the cell count

// One draw from the `count` cells at `cells`. A table of one cell is a certain outcome: no draw, so
// deterministic steps leave the random stream alone (docs/semantics.md, "Monte Carlo draws").
inline std::int32_t draw(Xoshiro256& rng, const AliasCell* cells, std::uint32_t count) {
  if (count == 1) return cells[0].own;
  const AliasWide x = static_cast<AliasWide>(rng.next()) * count;
  const AliasCell& cell = cells[static_cast<std::uint64_t>(x >> 64)];
  return static_cast<std::uint64_t>(x) < cell.threshold ? cell.own : cell.alias;
}

}  // namespace mrsc::mc
