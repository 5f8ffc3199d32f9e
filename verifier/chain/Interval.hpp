// Closed intervals of doubles with outward rounding: the number type of the interval chain, whose every
// transition encloses its value at every point of a parameter box (docs/exact-analysis.md, bounds).
#pragma once

#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Probability.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mrsc {

// Round-to-nearest is off by at most half an ulp, so one step of nextafter outward encloses the exact
// result of every operation (no rounding-mode switches, which compilers may reorder).
inline double down(double x) { return x == 0.0 || std::isinf(x) ? x : std::nextafter(x, -std::numeric_limits<double>::infinity()); }
inline double up(double x) { return x == 0.0 || std::isinf(x) ? x : std::nextafter(x, std::numeric_limits<double>::infinity()); }

struct Interval {
  double lo = 0.0, hi = 0.0;

  Interval() = default;
  Interval(double x) : lo(x), hi(x) {}            // NOLINT: an exact constant
  Interval(int x) : lo(x), hi(x) {}               // NOLINT
  Interval(unsigned x) : lo(x), hi(x) {}          // NOLINT
  Interval(long x) : lo(static_cast<double>(x)), hi(static_cast<double>(x)) {}  // NOLINT (exact below 2^53)
  Interval(unsigned long x) : lo(static_cast<double>(x)), hi(static_cast<double>(x)) {}  // NOLINT
  Interval(double l, double h) : lo(l), hi(h) {}

  bool point() const { return lo == hi; }

  Interval& operator+=(const Interval& o) {
    // Adding an exact 0 stays exact (most of the kernel's sums start from 0).
    lo = o.lo == 0.0 ? lo : lo == 0.0 ? o.lo : down(lo + o.lo);
    hi = o.hi == 0.0 ? hi : hi == 0.0 ? o.hi : up(hi + o.hi);
    return *this;
  }
  Interval& operator-=(const Interval& o) {
    const double l = lo - o.hi, h = hi - o.lo;
    lo = o.hi == 0.0 ? l : down(l);
    hi = o.lo == 0.0 ? h : up(h);
    return *this;
  }
  Interval& operator*=(const Interval& o) {
    if (lo >= 0.0 && o.lo >= 0.0) {  // the kernel's case: products of probabilities and counts
      lo = mul_down(lo, o.lo);
      hi = mul_up(hi, o.hi);
      return *this;
    }
    const double c[4] = {lo * o.lo, lo * o.hi, hi * o.lo, hi * o.hi};
    lo = down(*std::min_element(c, c + 4));
    hi = up(*std::max_element(c, c + 4));
    return *this;
  }
  Interval& operator/=(const Interval& o) {
    if (o.lo <= 0.0 && o.hi >= 0.0) {  // never in the kernel (it divides by counts and 1 - idle > 0)
      lo = -std::numeric_limits<double>::infinity();
      hi = std::numeric_limits<double>::infinity();
      return *this;
    }
    const double c[4] = {lo / o.lo, lo / o.hi, hi / o.lo, hi / o.hi};
    const bool exact = o.point() && (o.lo == 1.0);
    lo = exact ? lo : down(*std::min_element(c, c + 4));
    hi = exact ? hi : up(*std::max_element(c, c + 4));
    return *this;
  }
  friend Interval operator+(Interval a, const Interval& b) { return a += b; }
  friend Interval operator-(Interval a, const Interval& b) { return a -= b; }
  friend Interval operator*(Interval a, const Interval& b) { return a *= b; }
  friend Interval operator/(Interval a, const Interval& b) { return a /= b; }
  // Equal as enclosures; for a point interval that is equality of the value everywhere in the box.
  friend bool operator==(const Interval& a, const Interval& b) { return a.lo == b.lo && a.hi == b.hi; }

  static double mul_down(double a, double b) {
    const double r = a * b;
    return a == 0.0 || b == 0.0 || a == 1.0 || b == 1.0 ? r : down(r);
  }
  static double mul_up(double a, double b) {
    const double r = a * b;
    return a == 0.0 || b == 0.0 || a == 1.0 || b == 1.0 ? r : up(r);
  }
};

// The enclosure of an exact rational: its nearest double when that is exact, else one ulp either side.
inline Interval enclose(const mpq_class& q) {
  const double d = q.get_d();
  if (std::isfinite(d) && mpq_class(d) == q) return Interval(d);
  return Interval(down(d), up(d));
}

// The parameter box the interval chain is built over: one interval per parameter. Set by a BoxScope
// around build_chain<Interval> (the kernel is single-threaded). The parameters are either the model's
// named ones (expressions, in the model's order) or, when BuildOptions::parameters is set, the rule
// probabilities it lists (as for gradients, RobotOutcomes.hpp): the rule's probability ranges over
// [low[k], high[k]] for its parameter k.
struct ParameterBox {
  std::vector<double> low, high;
  // The named parameters' intervals (all of the model's, in its order; a fixed one as a point), for
  // expressions. Empty: an expression is taken at the model's current point.
  std::vector<ParamInterval> named;
};
inline const ParameterBox*& current_parameter_box() {
  static thread_local const ParameterBox* box = nullptr;
  return box;
}
class BoxScope {
public:
  explicit BoxScope(const ParameterBox* box) : saved_(current_parameter_box()) { current_parameter_box() = box; }
  ~BoxScope() { current_parameter_box() = saved_; }
  BoxScope(const BoxScope&) = delete;
  BoxScope& operator=(const BoxScope&) = delete;

private:
  const ParameterBox* saved_;
};

// A probability over the box. A literal is its exact value enclosed; an expression over named
// parameters its range over current_parameter_box() (Probability::range, outward rounded).
Interval prob_interval(const Probability& p);

template <>
inline Interval prob<Interval>(const Probability& p) {
  return prob_interval(p);
}
template <>
inline Interval seeded<Interval>(const Probability& p, int parameter, int /*parameters*/) {
  const ParameterBox* box = current_parameter_box();
  if (parameter < 0 || !box || static_cast<std::size_t>(parameter) >= box->low.size()) return prob_interval(p);
  return Interval(box->low[static_cast<std::size_t>(parameter)], box->high[static_cast<std::size_t>(parameter)]);
}
template <>
inline Interval binomial<Interval>(unsigned n, unsigned k) {
  if (n <= 50) return Interval(binomial<double>(n, k));  // exact: below 2^53 and computed exactly
  const double b = binomial<double>(n, k);
  // Long double products (n <= 1000): relative error below 1e-15; lgamma beyond: about n * 1e-16.
  const double rel = n <= 1000 ? 1e-12 : 1e-16 * n + 1e-12;
  return Interval(b * (1 - rel), b * (1 + rel));
}

inline double to_double(const Interval& x) { return 0.5 * (x.lo + x.hi); }
// Skipped only when it is 0 at every point of the box; kept when it may be positive anywhere.
inline bool is_zero(const Interval& x) { return x.lo == 0.0 && x.hi == 0.0; }
inline bool is_positive(const Interval& x) { return x.hi > 0.0; }

}  // namespace mrsc
