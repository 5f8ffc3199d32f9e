// Outward-rounded arithmetic and the greedy row optimum of an interval Markov chain, shared by the
// reach bounds (ImcReach.cpp) and the E[rounds] bounds (ImcReward.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mrsc::solver::imc {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// One ulp outward after a round-to-nearest operation encloses its exact result (as in
// verifier/chain/Interval.hpp), on values in [0, +inf]: exact zeros, ones and infinities stay exact,
// and 0 * inf is 0 (an entry that carries no mass adds nothing).
inline double down(double x) { return x == 0.0 || std::isinf(x) ? x : std::nextafter(x, -kInf); }
inline double up(double x) { return x == 0.0 || std::isinf(x) ? x : std::nextafter(x, kInf); }
inline double mul_down(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  if (std::isinf(a) || std::isinf(b)) return kInf;
  return a == 1.0 || b == 1.0 ? a * b : down(a * b);
}
inline double mul_up(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  if (std::isinf(a) || std::isinf(b)) return kInf;
  return a == 1.0 || b == 1.0 ? a * b : up(a * b);
}
inline double add_down(double a, double b) { return b == 0.0 ? a : a == 0.0 ? b : down(a + b); }
inline double add_up(double a, double b) { return b == 0.0 ? a : a == 0.0 ? b : up(a + b); }

// A row's entries (value v, probability in [l, u]) in the order the greedy fills them: highest value
// first for the max, lowest first for the min. Entry is any type with members v, l, u.
template <class Entry>
void order(std::vector<Entry>& row, bool maximize) {
  if (maximize)
    std::stable_sort(row.begin(), row.end(), [](const Entry& a, const Entry& b) { return a.v > b.v; });
  else
    std::stable_sort(row.begin(), row.end(), [](const Entry& a, const Entry& b) { return a.v < b.v; });
}

// The greedy optimum over {l <= p <= u, sum p = 1} of sum p v (values >= 0), rounded so that the
// result is <= the true minimum (maximize = false) or >= the true maximum. For the min: every product
// and sum rounded down, the remaining mass 1 - sum l rounded down and the room u - l of each entry
// rounded up; the filling lowest-first is increasing in the mass and non-increasing in the room, so
// each rounding only lowers the result. The max mirrors it.
template <class Entry>
double greedy_value(std::vector<Entry>& row, bool maximize) {
  order(row, maximize);
  double value = 0.0, low_sum = 0.0;
  for (const Entry& e : row) {
    value = maximize ? add_up(value, mul_up(e.l, e.v)) : add_down(value, mul_down(e.l, e.v));
    low_sum = maximize ? add_down(low_sum, e.l) : add_up(low_sum, e.l);
  }
  double left = maximize ? up(1.0 - low_sum) : down(1.0 - low_sum);
  if (low_sum == 0.0) left = 1.0;
  for (const Entry& e : row) {
    if (!(left > 0.0)) break;
    const double room = e.u == e.l ? 0.0 : up(e.u - e.l);
    const double take = std::min(room, left);
    if (take <= 0.0) continue;
    value = maximize ? add_up(value, mul_up(take, e.v)) : add_down(value, mul_down(take, e.v));
    left = take == left ? 0.0 : (maximize ? up(left - take) : down(left - take));
  }
  return value;
}

}  // namespace mrsc::solver::imc
