// A probability as the model file states it: an exact rational (GMP) together with its double.
// The rational solver (docs/exact-analysis.md) uses the exact value; every other engine the double.
// A probability written as an expression over named parameters also keeps that (shared) expression;
// its value is then the expression's value at the model's current parameter point (Parameters.hpp).
#pragma once

#include <gmpxx.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace mrsc {

class Expression;  // mrsc/model/Expression.hpp; kept out of this header, which everything includes

class Probability {
public:
  Probability() : exact_(0), value_(0.0) {}
  explicit Probability(const mpq_class& q) : exact_(q), value_(q.get_d()) { exact_.canonicalize(); }

  // A probability given by an expression, with its value at the current parameter point.
  static Probability from_expression(std::shared_ptr<const Expression> e, const mpq_class& value) {
    Probability p(value);
    p.expression_ = std::move(e);
    return p;
  }

  static Probability zero() { return Probability(mpq_class(0)); }
  static Probability one() { return Probability(mpq_class(1)); }

  // Reads a probability literal: a decimal ("0.5", "1", "1e-3", ".25") read exactly, or a fraction
  // of integers ("1/6"). Returns nullopt and sets *why when the text is not such a number; does not
  // check the range [0, 1] (the validator does, to name the field).
  static std::optional<Probability> parse(std::string_view text, std::string* why = nullptr);

  const mpq_class& exact() const { return exact_; }
  double value() const { return value_; }

  // The expression this probability was written as, or nullptr for a literal.
  const Expression* expression() const { return expression_.get(); }
  const std::shared_ptr<const Expression>& shared_expression() const { return expression_; }
  // The same expression at another point: the value changes, the expression stays.
  void set_value(const mpq_class& q) {
    exact_ = q;
    exact_.canonicalize();
    value_ = exact_.get_d();
  }

  bool is_zero() const { return sgn(exact_) == 0; }
  bool is_one() const { return exact_ == 1; }

  // The shortest exact text: a terminating decimal when there is one ("0.115"), else "p/q".
  std::string text() const;
  // What the model file says: the expression as written when there is one, else text().
  std::string source_text() const;

  template <class Scalar>
  Scalar as() const;

  // Equal values (at the current point); the expressions are not compared.
  friend bool operator==(const Probability& a, const Probability& b) { return a.exact_ == b.exact_; }

private:
  mpq_class exact_;
  double value_;
  std::shared_ptr<const Expression> expression_;
};

template <>
inline double Probability::as<double>() const { return value_; }
template <>
inline mpq_class Probability::as<mpq_class>() const { return exact_; }

// The exact decimal or fraction text of any rational (the same rules as Probability::text).
std::string exact_text(const mpq_class& q);

}  // namespace mrsc
