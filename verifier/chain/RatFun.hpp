// Rational functions of chosen model parameters as a Scalar of the exact engine (mrsc analyze
// --parametric): a constant is an exact rational, anything else a GiNaC expression behind a pimpl.
#pragma once

#include "mrsc/model/Probability.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"

#include <gmpxx.h>

#include <memory>
#include <string>
#include <vector>

namespace mrsc {

// The parameters a RatFun chain keeps as symbols, and the point the others are evaluated at. Set for
// the duration of one build by a RatFunScope (the kernel is single-threaded): prob<RatFun> reads it.
struct RatFunParameters {
  std::vector<std::string> names;  // every model parameter, by index
  std::vector<mpq_class> point;    // every model parameter's current value, by index
  std::vector<int> free;           // the indices kept as symbols, in the order of the caller
};

// A rational function in the free parameters with rational coefficients, always in normal form
// (numerator and denominator coprime, GiNaC's normal()), so that equality and "is it the zero
// function" are exact structural tests. Constants never touch GiNaC: most of the kernel's arithmetic
// is on numbers even when some probabilities carry a parameter.
class RatFun;
RatFun ratfun_of(const Probability& p);

class RatFun {
public:
  struct Impl;  // a GiNaC::ex in normal form (RatFun.cpp, the one file that includes ginac.h)

  RatFun() = default;
  RatFun(int v) : c_(v) {}                  // NOLINT: a constant
  RatFun(unsigned v) : c_(v) {}             // NOLINT
  RatFun(long v) : c_(v) {}                 // NOLINT
  RatFun(unsigned long v) : c_(v) {}        // NOLINT
  RatFun(const mpq_class& v) : c_(v) {}     // NOLINT
  // The symbol of free parameter k (an index into RatFunParameters::free) of the current scope.
  static RatFun symbol(int k);

  bool is_constant() const { return !f_; }
  const mpq_class& constant() const { return c_; }  // meaningful when is_constant()
  bool is_zero_function() const { return !f_ && sgn(c_) == 0; }

  RatFun& operator+=(const RatFun& o);
  RatFun& operator-=(const RatFun& o);
  RatFun& operator*=(const RatFun& o);
  RatFun& operator/=(const RatFun& o);  // throws AnalysisError on division by the zero function
  friend RatFun operator+(RatFun a, const RatFun& b) { return a += b; }
  friend RatFun operator-(RatFun a, const RatFun& b) { return a -= b; }
  friend RatFun operator*(RatFun a, const RatFun& b) { return a *= b; }
  friend RatFun operator/(RatFun a, const RatFun& b) { return a /= b; }
  friend bool operator==(const RatFun& a, const RatFun& b);

  // The exact value with free parameter k of `parameters` at values[k]; throws AnalysisError when the
  // denominator vanishes there.
  mpq_class evaluate(const RatFunParameters& parameters, const std::vector<mpq_class>& values) const;
  // Text sympy reads: "(N)/(D)" ("N" when D = 1), `**` for powers, `*` explicit, p/q rationals.
  std::string sympy() const;
  // Text PRISM reads: powers written out as products, rationals as (p/q).
  std::string prism() const;
  // The total degree of numerator and denominator (0 for a constant).
  int numerator_degree() const;
  int denominator_degree() const;

private:
  mpq_class c_{0};
  std::shared_ptr<const Impl> f_;  // null: the constant c_
  explicit RatFun(std::shared_ptr<const Impl> f);
  friend RatFun ratfun_of(const Probability& p);
  void set(std::shared_ptr<const Impl> f);  // normalises: a constant result becomes c_
};

// Installs the parameters prob<RatFun> reads for its lifetime (one build at a time, this thread).
class RatFunScope {
public:
  explicit RatFunScope(const RatFunParameters& parameters);
  ~RatFunScope();
  RatFunScope(const RatFunScope&) = delete;
  RatFunScope& operator=(const RatFunScope&) = delete;

private:
  const RatFunParameters* previous_;
  void* previous_cache_;  // the enclosing scope's expression cache
};

// A probability as a function of the free parameters: its expression with the free parameters as
// symbols and every other parameter at its current value; a literal (or an expression of no free
// parameter) is its exact rational.
RatFun ratfun_of(const Probability& p);

template <>
inline RatFun prob<RatFun>(const Probability& p) {
  return ratfun_of(p);
}
template <>
inline RatFun binomial<RatFun>(unsigned n, unsigned k) {
  return RatFun(binomial<mpq_class>(n, k));
}

// The value at the scope's current point (for the double-valued side checks and messages).
double to_double(const RatFun& x);
// Structural tests, as for Dual: a term is zero only when it is the zero function. Probabilities of
// the free parameters are never 0 or 1 at the current point unless they are that constant everywhere
// (analyze --parametric checks that first), so the chain's shape is the one it has at every point near it.
inline bool is_zero(const RatFun& x) { return x.is_zero_function(); }
inline bool is_positive(const RatFun& x) { return !x.is_zero_function() && (!x.is_constant() || sgn(x.constant()) > 0); }

}  // namespace mrsc
