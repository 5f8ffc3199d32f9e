// The two number types the exact engine is instantiated for: double and exact GMP rationals.
// Small helpers so templated code reads the same for both (probability lookup, binomials, text).
#pragma once

#include "mrsc/model/Probability.hpp"

#include <gmpxx.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace mrsc {

template <class Scalar>
inline Scalar prob(const Probability& p) {
  return p.as<Scalar>();
}

// A rule probability that may be a parameter of a gradient (Dual.hpp seeds its derivative); for
// plain numbers it is just the probability.
template <class Scalar>
inline Scalar seeded(const Probability& p, int /*parameter*/, int /*parameters*/) {
  return prob<Scalar>(p);
}

inline double to_double(double x) { return x; }
inline double to_double(const mpq_class& x) { return x.get_d(); }

inline bool is_zero(double x) { return x == 0.0; }
inline bool is_zero(const mpq_class& x) { return sgn(x) == 0; }
inline bool is_positive(double x) { return x > 0.0; }
inline bool is_positive(const mpq_class& x) { return sgn(x) > 0; }

// Binomial coefficients C(n, k) for multinomial weights. Doubles: exact for small n, relative error
// about 1e-15 beyond (lgamma); rationals: exact (mpz).
template <class Scalar>
Scalar binomial(unsigned n, unsigned k);

template <>
inline double binomial<double>(unsigned n, unsigned k) {
  if (k > n) return 0.0;
  if (k > n - k) k = n - k;
  if (n <= 1000) {
    // Multiplicative formula in long double: every partial product is an integer, so this is exact
    // while it fits the 64-bit mantissa and accurate to rounding beyond.
    long double r = 1.0L;
    for (unsigned i = 1; i <= k; ++i) r = r * static_cast<long double>(n - k + i) / static_cast<long double>(i);
    return static_cast<double>(r);
  }
  return std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0));
}

template <>
inline mpq_class binomial<mpq_class>(unsigned n, unsigned k) {
  if (k > n) return mpq_class(0);
  mpz_class r;
  mpz_bin_uiui(r.get_mpz_t(), n, k);
  return mpq_class(r);
}

// Adds p to the entry of `key` in a short list of (key, value) pairs, appending it when new. The
// kernel's per-round lists (task states entered, terminals reached) have a handful of entries.
template <class Scalar, class Key>
void accumulate(std::vector<std::pair<Key, Scalar>>& into, const Key& key, const Scalar& p) {
  for (auto& [k, value] : into)
    if (k == key) {
      value += p;
      return;
    }
  into.emplace_back(key, p);
}

}  // namespace mrsc
