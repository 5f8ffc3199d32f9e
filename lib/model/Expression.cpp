// Parameter expressions (see Expression.hpp): a recursive-descent parser with column-accurate errors,
// exact and double evaluation, and outward-rounded interval evaluation for the range checks.
#include "mrsc/model/Expression.hpp"

#include "mrsc/model/Probability.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrsc {
namespace {

constexpr int kMaxDepth = 200;            // nesting guard: "((((...": an error, not a stack overflow
constexpr std::size_t kMaxText = 10000;   // an expression is a line of a model file

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

struct ParseFailure {
  std::string message;
};

class Parser {
public:
  Parser(std::string_view text, const std::vector<std::string>& names, std::vector<Expression::Node>& nodes)
      : s_(text), names_(names), nodes_(nodes) {}

  int parse_all() {
    skip();
    if (i_ == s_.size()) fail("expected a number or a parameter name, found nothing");
    int root = sum(0);
    skip();
    if (i_ != s_.size()) fail("expected an operator (+ - * /) or the end, found " + found());
    return root;
  }

private:
  std::string_view s_;
  const std::vector<std::string>& names_;
  std::vector<Expression::Node>& nodes_;
  std::size_t i_ = 0;

  [[noreturn]] void fail(const std::string& what) const { fail_at(i_, what); }
  [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
    throw ParseFailure{"column " + std::to_string(at + 1) + ": " + what};
  }
  std::string found() const {
    if (i_ >= s_.size()) return "the end";
    return std::string("'") + s_[i_] + "'";
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  int add(Expression::Kind k, int a, int b) {
    Expression::Node n{k, mpq_class(0), -1, a, b};
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }

  // sum := product (('+' | '-') product)*
  int sum(int depth) {
    int left = product(depth);
    for (;;) {
      skip();
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) {
        const auto k = s_[i_] == '+' ? Expression::Kind::Add : Expression::Kind::Sub;
        ++i_;
        int right = product(depth);
        left = add(k, left, right);
      } else {
        return left;
      }
    }
  }

  // product := unary (('*' | '/') unary)*
  int product(int depth) {
    int left = unary(depth);
    for (;;) {
      skip();
      if (i_ < s_.size() && (s_[i_] == '*' || s_[i_] == '/')) {
        const auto k = s_[i_] == '*' ? Expression::Kind::Mul : Expression::Kind::Div;
        ++i_;
        int right = unary(depth);
        left = add(k, left, right);
      } else {
        return left;
      }
    }
  }

  // unary := ('-' | '+') unary | primary
  int unary(int depth) {
    if (depth > kMaxDepth) fail("the expression is nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)");
    skip();
    if (i_ < s_.size() && s_[i_] == '-') {
      ++i_;
      int a = unary(depth + 1);
      return add(Expression::Kind::Neg, a, -1);
    }
    if (i_ < s_.size() && s_[i_] == '+') {
      ++i_;
      return unary(depth + 1);
    }
    return primary(depth);
  }

  // primary := number | name | '(' sum ')'
  int primary(int depth) {
    skip();
    if (i_ >= s_.size()) fail("expected a number, a parameter name or '(', found the end");
    const char c = s_[i_];
    if (c == '(') {
      const std::size_t open = i_++;
      int inner = sum(depth + 1);
      skip();
      if (i_ >= s_.size() || s_[i_] != ')')
        fail("expected ')' to close the '(' at column " + std::to_string(open + 1) + ", found " + found());
      ++i_;
      return inner;
    }
    if (is_digit(c) || (c == '.' && i_ + 1 < s_.size() && is_digit(s_[i_ + 1]))) return number();
    if (is_name_start(c)) return name();
    fail("expected a number, a parameter name or '(', found " + found());
  }

  // digits [. digits] [e [+-] digits], handed to Probability::parse so both read numbers alike.
  int number() {
    const std::size_t start = i_;
    while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      std::size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j < s_.size() && is_digit(s_[j])) {
        i_ = j;
        while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
      }
    }
    if (i_ < s_.size() && (is_name_char(s_[i_]) || s_[i_] == '.'))
      fail("expected an operator (+ - * /) after the number, found " + found());
    std::string why;
    auto p = Probability::parse(s_.substr(start, i_ - start), &why);
    if (!p) fail_at(start, why);
    const int id = add(Expression::Kind::Number, -1, -1);
    nodes_[static_cast<std::size_t>(id)].number = p->exact();
    return id;
  }

  int name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
    const std::string n(s_.substr(start, i_ - start));
    auto it = std::find(names_.begin(), names_.end(), n);
    if (it == names_.end()) {
      std::string declared;
      for (const auto& d : names_) declared += (declared.empty() ? "" : ", ") + d;
      fail_at(start, "'" + n + "' is not a declared parameter (" +
                         (declared.empty() ? std::string("the model declares no parameters") : "declared: " + declared) + ")");
    }
    const int id = add(Expression::Kind::Parameter, -1, -1);
    nodes_[static_cast<std::size_t>(id)].parameter = static_cast<int>(it - names_.begin());
    return id;
  }
};

double down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
double up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

// Outward rounding only where the operation was inexact, so that exact results (1 - 1 = 0, 0 * x)
// stay points and an identity such as 1 - 0.985 * (1 - p) <= 1 at p = 1 can be proved. Exactness is
// tested with error-free transformations: TwoSum for + and -, an FMA remainder for * and /.
bool sum_exact(double a, double b, double s) {
  if (!std::isfinite(s)) return false;
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb) == 0;
}
bool product_exact(double a, double b, double p) { return std::isfinite(p) && std::fma(a, b, -p) == 0; }
bool quotient_exact(double a, double b, double q) { return std::isfinite(q) && std::fma(q, b, -a) == 0; }

double add_down(double a, double b) { const double s = a + b; return sum_exact(a, b, s) ? s : down(s); }
double add_up(double a, double b) { const double s = a + b; return sum_exact(a, b, s) ? s : up(s); }

// The tightest double interval around a rational: the point itself when the double is exact.
ParamInterval enclose(const mpq_class& q) {
  const double d = q.get_d();
  if (std::isfinite(d) && mpq_class(d) == q) return {d, d};
  return {down(d), up(d)};
}

// Interval product: the extremes of the four corner products, each rounded outward.
// Interval product and quotient: the extremes of the four corner results, each widened by an ulp
// toward its side unless it was exact.
template <class Op, class Exact>
ParamInterval corners(ParamInterval x, ParamInterval y, Op op, Exact exact) {
  const double xs[2] = {x.low, x.high}, ys[2] = {y.low, y.high};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double a : xs)
    for (double b : ys) {
      const double v = op(a, b);
      if (std::isnan(v)) return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      const bool ex = exact(a, b, v);
      lo = std::min(lo, ex ? v : down(v));
      hi = std::max(hi, ex ? v : up(v));
    }
  return {lo, hi};
}

ParamInterval mul(ParamInterval x, ParamInterval y) {
  return corners(x, y, [](double a, double b) { return a * b; }, product_exact);
}

ParamInterval div(ParamInterval x, ParamInterval y) {
  if (y.low <= 0 && y.high >= 0) throw std::domain_error("division by an interval that contains 0");
  return corners(x, y, [](double a, double b) { return a / b; }, quotient_exact);
}

}  // namespace

std::optional<Expression> Expression::parse(std::string_view text, const std::vector<std::string>& names, std::string* why) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  std::size_t lead = 0;
  while (lead < text.size() && std::isspace(static_cast<unsigned char>(text[lead]))) ++lead;
  if (text.size() > kMaxText) {
    if (why) *why = "column 1: the expression is longer than " + std::to_string(kMaxText) + " characters";
    return std::nullopt;
  }
  Expression e;
  try {
    Parser p(text, names, e.nodes_);
    e.root_ = p.parse_all();
  } catch (const ParseFailure& f) {
    if (why) *why = f.message;
    return std::nullopt;
  }
  e.text_ = std::string(text.substr(lead));
  return e;
}

mpq_class Expression::evaluate(const std::vector<mpq_class>& point) const {
  std::vector<mpq_class> v(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    switch (n.kind) {
      case Kind::Number: v[i] = n.number; break;
      case Kind::Parameter: v[i] = point.at(static_cast<std::size_t>(n.parameter)); break;
      case Kind::Add: v[i] = v[static_cast<std::size_t>(n.a)] + v[static_cast<std::size_t>(n.b)]; break;
      case Kind::Sub: v[i] = v[static_cast<std::size_t>(n.a)] - v[static_cast<std::size_t>(n.b)]; break;
      case Kind::Mul: v[i] = v[static_cast<std::size_t>(n.a)] * v[static_cast<std::size_t>(n.b)]; break;
      case Kind::Div:
        if (sgn(v[static_cast<std::size_t>(n.b)]) == 0) throw std::domain_error("division by zero in '" + text_ + "'");
        v[i] = v[static_cast<std::size_t>(n.a)] / v[static_cast<std::size_t>(n.b)];
        break;
      case Kind::Neg: v[i] = -v[static_cast<std::size_t>(n.a)]; break;
    }
  }
  return v.at(static_cast<std::size_t>(root_));
}

double Expression::evaluate(const std::vector<double>& point) const {
  std::vector<double> v(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const double a = n.a >= 0 ? v[static_cast<std::size_t>(n.a)] : 0.0;
    const double b = n.b >= 0 ? v[static_cast<std::size_t>(n.b)] : 0.0;
    switch (n.kind) {
      case Kind::Number: v[i] = n.number.get_d(); break;
      case Kind::Parameter: v[i] = point.at(static_cast<std::size_t>(n.parameter)); break;
      case Kind::Add: v[i] = a + b; break;
      case Kind::Sub: v[i] = a - b; break;
      case Kind::Mul: v[i] = a * b; break;
      case Kind::Div: v[i] = a / b; break;
      case Kind::Neg: v[i] = -a; break;
    }
  }
  return v.at(static_cast<std::size_t>(root_));
}

ParamInterval Expression::range(const std::vector<ParamInterval>& box) const {
  // Affine in each parameter and without a parameter in a divisor (every probability the construction
  // front end writes, e.g. "(1 - place) + place" or "perceive * (1 - misread) / 2"): the extremes over
  // a box are at its vertices, so evaluating them exactly gives the range itself, where interval
  // arithmetic would treat the two occurrences of a parameter as unrelated ([0.994, 1.006] for the
  // first example over place in [0.982, 0.988]).
  const std::vector<int> used = parameters_used();
  bool affine = !used.empty() && used.size() <= 10 && !has_parameter_divisor();
  for (int id : used) {
    const auto d = degree(id);
    affine = affine && d && *d <= 1;
  }
  if (affine) {
    std::vector<mpq_class> point(box.size());
    for (std::size_t k = 0; k < box.size(); ++k) point[k] = mpq_class(box[k].low);
    std::optional<mpq_class> lo, hi;
    for (std::uint32_t corner = 0; corner < (1u << used.size()); ++corner) {
      for (std::size_t j = 0; j < used.size(); ++j) {
        const ParamInterval& x = box.at(static_cast<std::size_t>(used[j]));
        point[static_cast<std::size_t>(used[j])] = mpq_class((corner >> j) & 1u ? x.high : x.low);
      }
      const mpq_class value = evaluate(point);
      if (!lo || value < *lo) lo = value;
      if (!hi || value > *hi) hi = value;
    }
    return ParamInterval{enclose(*lo).low, enclose(*hi).high};
  }
  std::vector<ParamInterval> v(nodes_.size(), ParamInterval{0, 0});
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const ParamInterval a = n.a >= 0 ? v[static_cast<std::size_t>(n.a)] : ParamInterval{0, 0};
    const ParamInterval b = n.b >= 0 ? v[static_cast<std::size_t>(n.b)] : ParamInterval{0, 0};
    switch (n.kind) {
      case Kind::Number: v[i] = enclose(n.number); break;
      case Kind::Parameter: v[i] = box.at(static_cast<std::size_t>(n.parameter)); break;
      case Kind::Add: v[i] = {add_down(a.low, b.low), add_up(a.high, b.high)}; break;
      case Kind::Sub: v[i] = {add_down(a.low, -b.high), add_up(a.high, -b.low)}; break;
      case Kind::Mul: v[i] = mul(a, b); break;
      case Kind::Div: v[i] = div(a, b); break;
      case Kind::Neg: v[i] = {-a.high, -a.low}; break;
    }
  }
  return v.at(static_cast<std::size_t>(root_));
}

std::vector<int> Expression::parameters_used() const {
  std::vector<int> out;
  for (const Node& n : nodes_)
    if (n.kind == Kind::Parameter) out.push_back(n.parameter);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool Expression::is_constant() const {
  return std::none_of(nodes_.begin(), nodes_.end(), [](const Node& n) { return n.kind == Kind::Parameter; });
}

std::optional<int> Expression::degree(int parameter) const {
  constexpr int kNotPolynomial = -1;
  std::vector<int> d(nodes_.size(), 0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const int a = n.a >= 0 ? d[static_cast<std::size_t>(n.a)] : 0;
    const int b = n.b >= 0 ? d[static_cast<std::size_t>(n.b)] : 0;
    const bool bad = a == kNotPolynomial || (n.b >= 0 && b == kNotPolynomial);
    switch (n.kind) {
      case Kind::Number: d[i] = 0; break;
      case Kind::Parameter: d[i] = n.parameter == parameter ? 1 : 0; break;
      case Kind::Add:
      case Kind::Sub: d[i] = bad ? kNotPolynomial : std::max(a, b); break;
      case Kind::Mul: d[i] = bad ? kNotPolynomial : a + b; break;
      case Kind::Div: d[i] = bad || b != 0 ? kNotPolynomial : a; break;
      case Kind::Neg: d[i] = a; break;
    }
  }
  const int r = d.at(static_cast<std::size_t>(root_));
  if (r == kNotPolynomial) return std::nullopt;
  return r;
}

bool Expression::has_parameter_divisor() const {
  // A divisor depends on a parameter iff its subtree holds a Parameter node: mark bottom-up.
  std::vector<char> uses(nodes_.size(), 0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    uses[i] = n.kind == Kind::Parameter || (n.a >= 0 && uses[static_cast<std::size_t>(n.a)]) || (n.b >= 0 && uses[static_cast<std::size_t>(n.b)]);
    if (n.kind == Kind::Div && uses[static_cast<std::size_t>(n.b)]) return true;
  }
  return false;
}

}  // namespace mrsc
