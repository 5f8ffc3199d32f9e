// Forward-mode dual numbers: a value and its partial derivatives with respect to chosen rule
// probabilities. Building the chain with them gives Q, b and their exact derivatives in one pass.
#pragma once

#include "mrsc/model/Probability.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace mrsc {

struct Dual {
  double v = 0.0;
  std::vector<double> d;  // empty means all zero

  Dual() = default;
  Dual(double value) : v(value) {}                      // NOLINT: a constant
  Dual(int value) : v(value) {}                         // NOLINT
  Dual(unsigned value) : v(value) {}                    // NOLINT
  Dual(long value) : v(static_cast<double>(value)) {}   // NOLINT
  Dual(unsigned long value) : v(static_cast<double>(value)) {}  // NOLINT
  static Dual variable(double value, std::size_t index, std::size_t count) {
    Dual x(value);
    x.d.assign(count, 0.0);
    x.d[index] = 1.0;
    return x;
  }
  bool constant() const {
    for (double g : d)
      if (g != 0.0) return false;
    return true;
  }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    add(o.d, 1.0);
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    add(o.d, -1.0);
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    // (v + d)(w + e) = vw + (v e + w d)
    for (double& g : d) g *= o.v;
    add(o.d, v);
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    // (v/w)' = (d w - v e) / w^2 = d/w - (v/w) e/w
    double q = v / o.v;
    for (double& g : d) g /= o.v;
    add(o.d, -q / o.v);
    v = q;
    return *this;
  }
  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator*(Dual a, const Dual& b) { return a *= b; }
  friend Dual operator/(Dual a, const Dual& b) { return a /= b; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.constant() == b.constant() && (a.constant() || a.d == b.d); }

private:
  void add(const std::vector<double>& e, double scale) {
    if (e.empty()) return;
    if (d.empty()) d.assign(e.size(), 0.0);
    for (std::size_t i = 0; i < e.size(); ++i) d[i] += scale * e[i];
  }
};

template <>
inline Dual prob<Dual>(const Probability& p) {
  return Dual(p.value());
}
template <>
inline Dual seeded<Dual>(const Probability& p, int parameter, int parameters) {
  if (parameter < 0) return Dual(p.value());
  return Dual::variable(p.value(), static_cast<std::size_t>(parameter), static_cast<std::size_t>(parameters));
}
template <>
inline Dual binomial<Dual>(unsigned n, unsigned k) {
  return Dual(binomial<double>(n, k));
}

inline double to_double(const Dual& x) { return x.v; }
// A term is structurally zero only when its value and every derivative are: a rule at p = 0 or
// p = 1 still has a direction in which the chain changes, and the gradient must see it.
inline bool is_zero(const Dual& x) { return x.v == 0.0 && x.constant(); }
inline bool is_positive(const Dual& x) { return x.v > 0.0 || (x.v == 0.0 && !x.constant()); }

}  // namespace mrsc
