// The export's self-loop (SelfLoop.hpp). The row's left-to-right sum is nondecreasing in x (each
// rounded addition is), so the doubles x giving exactly 1.0 form an interval: found by bisection over
// the doubles' bit patterns, which for positive doubles are ordered as their values.
#include "mrsc/verifier/analysis/SelfLoop.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace mrsc {

double row_sum_in_order(const std::vector<double>& entries, std::size_t self, double x) {
  double s = 0.0;
  for (std::size_t k = 0; k < entries.size(); ++k) s += k == self ? x : entries[k];
  return s;
}

double closing_self_loop(const std::vector<double>& entries, std::size_t self, double others) {
  const double rest = 1.0 - others;
  const double start = rest > 0.0 ? rest : entries[self];
  auto sum = [&](double x) { return row_sum_in_order(entries, self, x); };
  // Almost always 1 - others or a neighbour closes the row: no search.
  if (sum(start) == 1.0) return start;
  double up = start, down = start;
  for (int k = 0; k < 4; ++k) {
    up = std::nextafter(up, 2.0);
    if (up <= 1.0 && sum(up) == 1.0) return up;
    down = std::nextafter(down, 0.0);
    if (down > 0.0 && sum(down) == 1.0) return down;
  }
  // The interval [lo, hi] of positive doubles <= 1 whose sum is exactly 1.0, by bit pattern.
  using Bits = std::uint64_t;
  auto value = [](Bits b) { return std::bit_cast<double>(b); };
  const Bits one = std::bit_cast<Bits>(1.0);
  if (sum(1.0) < 1.0) return start;  // not even x = 1 reaches 1.0
  Bits a = 1, b = one;                // lo: the smallest pattern in [1, one] with sum >= 1
  while (a < b) {
    const Bits m = a + (b - a) / 2;
    if (sum(value(m)) >= 1.0) b = m;
    else a = m + 1;
  }
  const Bits lo = a;
  if (sum(value(lo)) != 1.0) {
    // The sum jumps over 1.0 between lo - 1 and lo (an addition after the self-loop that is a rounding
    // tie, rounded to even, makes it skip
    // doubles): no double closes the row, so the one of the two whose sum is nearer 1.
    if (lo == 1) return start;  // even the smallest positive self-loop overshoots
    return 1.0 - sum(value(lo - 1)) <= sum(value(lo)) - 1.0 ? value(lo - 1) : value(lo);
  }
  a = lo, b = one;                          // hi: the largest pattern in [lo, one] with sum <= 1
  while (a < b) {
    const Bits m = a + (b - a + 1) / 2;
    if (sum(value(m)) <= 1.0) a = m;
    else b = m - 1;
  }
  return std::clamp(start, value(lo), value(a));
}

mpq_class closing_self_loop(const std::vector<mpq_class>& entries, std::size_t self, const mpq_class& others) {
  mpq_class rest = 1 - others;
  return sgn(rest) > 0 ? rest : entries[self];
}

}  // namespace mrsc
