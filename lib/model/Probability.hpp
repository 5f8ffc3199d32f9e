// A probability as the model file states it: an exact rational (GMP) together with its double.
// The rational solver (docs/exact-analysis.md) uses the exact value; every other engine the double.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace mrsc {

class Probability {
public:
  Probability() : exact_(0), value_(0.0) {}
  explicit Probability(const mpq_class& q) : exact_(q), value_(q.get_d()) { exact_.canonicalize(); }

  static Probability zero() { return Probability(mpq_class(0)); }
  static Probability one() { return Probability(mpq_class(1)); }

  // Reads a probability literal: a decimal ("0.5", "1", "1e-3", ".25") read exactly, or a fraction
  // of integers ("1/6"). Returns nullopt and sets *why when the text is not such a number; does not
  // check the range [0, 1] (the validator does, to name the field).
  static std::optional<Probability> parse(std::string_view text, std::string* why = nullptr);

  const mpq_class& exact() const { return exact_; }
  double value() const { return value_; }

  bool is_zero() const { return sgn(exact_) == 0; }
  bool is_one() const { return exact_ == 1; }

  // The shortest exact text: a terminating decimal when there is one ("0.115"), else "p/q".
  std::string text() const;

  template <class Scalar>
  Scalar as() const;

  friend bool operator==(const Probability& a, const Probability& b) { return a.exact_ == b.exact_; }

private:
  mpq_class exact_;
  double value_;
};

template <>
inline double Probability::as<double>() const { return value_; }
template <>
inline mpq_class Probability::as<mpq_class>() const { return exact_; }

// The exact decimal or fraction text of any rational (the same rules as Probability::text).
std::string exact_text(const mpq_class& q);

}  // namespace mrsc
