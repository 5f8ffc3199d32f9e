// Parameter expressions (lib/model/Expression.hpp): precedence and exact numbers checked against
// hand evaluation, errors with their column, and range() checked for soundness against exact
// evaluation at random points of random boxes.
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Probability.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include <random>

using namespace mrsc;

namespace {

const std::vector<std::string> kNames{"a", "b", "misread"};

Expression parse(const std::string& text) {
  std::string why;
  auto e = Expression::parse(text, kNames, &why);
  INFO(text << ": " << why);
  REQUIRE(e);
  return *e;
}

std::string error_of(const std::string& text) {
  std::string why;
  auto e = Expression::parse(text, kNames, &why);
  CHECK_FALSE(e);
  return why;
}

mpq_class q(long n, long d = 1) { return mpq_class(n, d); }

}  // namespace

TEST_CASE("expressions follow the usual precedence and read decimals exactly", "[expression]") {
  const std::vector<mpq_class> x{q(1, 10), q(3), q(23, 200)};
  CHECK(parse("1 - a * b").evaluate(x) == q(7, 10));            // * before -
  CHECK(parse("(1 - a) * b").evaluate(x) == q(27, 10));
  CHECK(parse("a - b - 1").evaluate(x) == q(-39, 10));          // left associative
  CHECK(parse("b / 2 / 3").evaluate(x) == q(1, 2));
  CHECK(parse("-a * -b").evaluate(x) == q(3, 10));              // unary minus binds tightest
  CHECK(parse("0.1 + 0.2").evaluate(x) == q(3, 10));            // exactly, not as doubles
  CHECK(parse("1/6").evaluate(x) == q(1, 6));
  CHECK(parse("1e-3 * b").evaluate(x) == q(3, 1000));
  CHECK(parse(".25").evaluate(x) == q(1, 4));
  CHECK(parse("0.985 * (1 - misread)").evaluate(x) == mpq_class(197, 200) * q(177, 200));
  // The number reading is Probability::parse's.
  for (const char* t : {"0.115", "23/200", "1e-9", "7"}) CHECK(parse(t).evaluate(x) == Probability::parse(t)->exact());
}

TEST_CASE("expressions report what they use", "[expression]") {
  CHECK(parse("b * a + a").parameters_used() == std::vector<int>{0, 1});
  CHECK(parse("1 - 1/3").is_constant());
  CHECK_FALSE(parse("misread").is_constant());
  CHECK(parse("  1 - a ").text() == "1 - a");
  CHECK(parse("a * a * b").degree(0) == 2);
  CHECK(parse("a * a * b").degree(1) == 1);
  CHECK(parse("b / (1 - a)").degree(0) == std::nullopt);
  CHECK(parse("a / 3").degree(0) == 1);
  CHECK(parse("b / (1 - a)").has_parameter_divisor());
  CHECK_FALSE(parse("a / 3").has_parameter_divisor());
}

TEST_CASE("expression errors name the column and what was expected", "[expression]") {
  CHECK_THAT(error_of("1 - p_slip"), Catch::Contains("column 5") && Catch::Contains("'p_slip' is not a declared parameter") && Catch::Contains("declared: a, b, misread"));
  CHECK_THAT(error_of("1 -"), Catch::Contains("column 4") && Catch::Contains("found the end"));
  CHECK_THAT(error_of("(a + b"), Catch::Contains("column 7") && Catch::Contains("expected ')'") && Catch::Contains("column 1"));
  CHECK_THAT(error_of("a b"), Catch::Contains("column 3") && Catch::Contains("expected an operator"));
  CHECK_THAT(error_of("2a"), Catch::Contains("column 2"));
  CHECK_THAT(error_of("a * * b"), Catch::Contains("column 5"));
  CHECK_THAT(error_of(""), Catch::Contains("found nothing"));
  CHECK_THAT(error_of(std::string(300, '(') + "a" + std::string(300, ')')), Catch::Contains("nested too deeply"));
}

TEST_CASE("exact evaluation refuses a division by zero", "[expression]") {
  CHECK_THROWS_AS(parse("1 / (a - a)").evaluate(std::vector<mpq_class>{q(1), q(1), q(1)}), std::domain_error);
  CHECK_THROWS_AS(parse("1 / a").range({{-1, 1}, {0, 0}, {0, 0}}), std::domain_error);
}

TEST_CASE("range() encloses every exact value on random boxes", "[expression][property]") {
  const char* texts[] = {"1 - a * b", "a * a - b", "(a - b) * (a + b) / (2 + misread * misread)", "0.1 * a - 0.3 / (1 + b * b)",
                         "-(a * b * misread) + 1/3", "a / (3 - b)"};
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> num(-1000, 1000);
  for (const char* t : texts) {
    const Expression e = parse(t);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<mpq_class> lo, hi;
      std::vector<ParamInterval> box;
      for (int i = 0; i < 3; ++i) {
        mpq_class x(num(rng), 1000), y(num(rng), 1000);
        if (x > y) std::swap(x, y);
        lo.push_back(x);
        hi.push_back(y);
        box.push_back({x.get_d(), y.get_d()});  // thousandths are within one rounding of their doubles
        box.back().low = std::nextafter(box.back().low, -1e300);
        box.back().high = std::nextafter(box.back().high, 1e300);
      }
      ParamInterval r{0, 0};
      try {
        r = e.range(box);
      } catch (const std::domain_error&) {
        continue;  // a divisor's interval holds 0: nothing to enclose
      }
      for (int k = 0; k < 20; ++k) {
        std::vector<mpq_class> x;
        for (int i = 0; i < 3; ++i) x.push_back(lo[static_cast<std::size_t>(i)] + (hi[static_cast<std::size_t>(i)] - lo[static_cast<std::size_t>(i)]) * mpq_class(k % 2 ? num(rng) + 1000 : (k / 2) % 2 * 2000, 2000));
        const mpq_class v = e.evaluate(x);
        INFO(t << " at trial " << trial << ": " << v.get_d() << " not in [" << r.low << ", " << r.high << "]");
        CHECK(mpq_class(r.low) <= v);
        CHECK(v <= mpq_class(r.high));
        // The double evaluation agrees with the exact one to rounding.
        std::vector<double> xd;
        for (const auto& xi : x) xd.push_back(xi.get_d());
        CHECK(e.evaluate(xd) == Approx(v.get_d()).margin(1e-12));
      }
    }
  }
}

TEST_CASE("range() is the exact range, rounded outward, of an expression affine in each parameter", "[expression]") {
  // Interval arithmetic alone gives (1 - a) + a over [0.982, 0.988] as [0.994, 1.006]; the vertices give 1.
  const std::vector<ParamInterval> box{{0.982, 0.988}, {0.25, 0.5}, {0.1, 0.2}};
  const ParamInterval one = parse("(1 - a) + a").range(box);
  CHECK(one.low <= 1.0);
  CHECK(one.high >= 1.0);
  CHECK(one.high - one.low < 1e-15);
  // a * (1 - b) is bilinear: its extremes are at corners, not where each factor is extreme alone.
  const ParamInterval r = parse("a * (1 - b) + b * misread").range(box);
  double lo = 10, hi = -10;
  for (double a : {0.982, 0.988})
    for (double b : {0.25, 0.5})
      for (double m : {0.1, 0.2}) {
        lo = std::min(lo, a * (1 - b) + b * m);
        hi = std::max(hi, a * (1 - b) + b * m);
      }
  CHECK(r.low <= lo);
  CHECK(r.high >= hi);
  CHECK(r.high - r.low < hi - lo + 1e-12);
  // Squares and parameters in a divisor keep interval arithmetic: sound, wider than the range.
  const ParamInterval sq = parse("a * a - a").range(box);
  CHECK(sq.low <= 0.982 * 0.982 - 0.988);
}
