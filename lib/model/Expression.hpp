// An immutable arithmetic expression over a model's named parameters (docs/model-format.md,
// "Parameters"): exact numbers, parameter names, + - * / and unary minus, read by recursive descent.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc {

// A closed interval of doubles.
struct ParamInterval {
  double low, high;
};

class Expression {
public:
  enum class Kind { Number, Parameter, Add, Sub, Mul, Div, Neg };
  // a, b: child node indices. Children always come before their parent in nodes(), so one pass in
  // index order evaluates the whole tree (no recursion however deep the expression).
  struct Node {
    Kind kind;
    mpq_class number;
    int parameter = -1;
    int a = -1, b = -1;
  };

  // names: the model's parameter names in declaration order; a name's index is its parameter id.
  // Numbers are read exactly as Probability::parse reads them (decimals with an optional exponent
  // read digit by digit; a fraction 1/6 is the division of two numbers, also exact). On failure
  // returns nullopt and sets *why to "column C: expected ..., found ..." (C 1-based in text).
  static std::optional<Expression> parse(std::string_view text, const std::vector<std::string>& names, std::string* why);

  // Exact; throws std::domain_error on division by zero. point[i] is the value of parameter i.
  mpq_class evaluate(const std::vector<mpq_class>& point) const;
  // Fast double evaluation (IEEE division by zero gives inf/nan, never throws).
  double evaluate(const std::vector<double>& point) const;

  // A sound enclosure of the expression's range over the box (one interval per parameter), every
  // operation rounded outward by one ulp; throws std::domain_error if a divisor's interval contains 0.
  ParamInterval range(const std::vector<ParamInterval>& box) const;

  const std::vector<Node>& nodes() const { return nodes_; }
  int root() const { return root_; }
  std::vector<int> parameters_used() const;  // sorted ids
  bool is_constant() const;                  // uses no parameter
  const std::string& text() const { return text_; }  // as written

  // An upper bound on the degree of the expression as a polynomial in `parameter` (0 when it does not
  // occur), or nullopt when the parameter occurs in a divisor (the expression is not a polynomial in it).
  std::optional<int> degree(int parameter) const;
  // Whether any divisor depends on a parameter.
  bool has_parameter_divisor() const;

private:
  std::vector<Node> nodes_;
  int root_ = -1;
  std::string text_;
};

}  // namespace mrsc
