// The interval formulas against published values (Newcombe 1998, Table II), against their defining
// equations evaluated independently (binomial tails, the score test), and the Hoeffding trial count.
#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/Interval.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mrsc;
using namespace mrsc::mc;

namespace {

// P(X <= k) for X ~ Bin(n, p), summed term by term in log space (independent of Boost's beta).
double binomial_cdf(int k, int n, double p) {
  double sum = 0.0;
  for (int i = 0; i <= k; ++i)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
                    (n - i) * std::log1p(-p));
  return sum;
}

double binomial_pmf(int k, int n, double p) {
  return std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                  (n - k) * std::log1p(-p));
}

}  // namespace

TEST_CASE("Wilson and Clopper-Pearson intervals match Newcombe's published 95% values", "[interval]") {
  struct Case {
    std::uint64_t k, n;
    double wilson_low, wilson_high, exact_low, exact_high;
  };
  // Newcombe, Statistics in Medicine 17 (1998) 857-872, Table II, methods 3 (score) and 5 (exact).
  const Case cases[] = {
      {81, 263, 0.2553, 0.3662, 0.2527, 0.3676},
      {15, 148, 0.0624, 0.1605, 0.0578, 0.1617},
      {0, 20, 0.0000, 0.1611, 0.0000, 0.1684},
      {1, 29, 0.0061, 0.1718, 0.0009, 0.1776},
  };
  for (const Case& c : cases) {
    INFO(c.k << "/" << c.n);
    const ProportionInterval w = wilson(c.k, c.n, 0.95);
    const ProportionInterval e = clopper_pearson(c.k, c.n, 0.95);
    CHECK(w.low == Approx(c.wilson_low).margin(5e-5));
    CHECK(w.high == Approx(c.wilson_high).margin(5e-5));
    CHECK(e.low == Approx(c.exact_low).margin(5e-5));
    CHECK(e.high == Approx(c.exact_high).margin(5e-5));
    CHECK(w.estimate == static_cast<double>(c.k) / static_cast<double>(c.n));
    CHECK(w.method == IntervalMethod::Wilson);
    CHECK(e.method == IntervalMethod::ClopperPearson);
  }
}

TEST_CASE("Clopper-Pearson ends are where a binomial tail equals alpha/2", "[interval]") {
  const int n = GENERATE(1, 7, 50, 400);
  const double confidence = GENERATE(0.9, 0.95, 0.999);
  const double alpha = 1.0 - confidence;
  for (int k = 0; k <= n; k += std::max(1, n / 9)) {
    INFO("k = " << k << ", n = " << n << ", confidence " << confidence);
    const ProportionInterval e = clopper_pearson(static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(n), confidence);
    if (k > 0) CHECK(1.0 - binomial_cdf(k - 1, n, e.low) == Approx(alpha / 2).epsilon(1e-6));  // P(X >= k | low)
    else CHECK(e.low == 0.0);
    if (k < n) CHECK(binomial_cdf(k, n, e.high) == Approx(alpha / 2).epsilon(1e-6));  // P(X <= k | high)
    else CHECK(e.high == 1.0);
  }
  // The closed forms at the ends: k = 0 gives high = 1 - (alpha/2)^(1/n).
  CHECK(clopper_pearson(0, 20, 0.95).high == Approx(1.0 - std::pow(0.025, 1.0 / 20)).epsilon(1e-12));
  CHECK(clopper_pearson(20, 20, 0.95).low == Approx(std::pow(0.025, 1.0 / 20)).epsilon(1e-12));
}

TEST_CASE("Wilson ends are the p at which the score test is exactly at its critical value", "[interval]") {
  const double z = two_sided_z(0.95);
  CHECK(z == Approx(1.959963984540054).epsilon(1e-12));
  for (auto [k, n] : {std::pair<int, int>{3, 10}, {50, 100}, {1, 1000}, {999, 1000}}) {
    const ProportionInterval w = wilson(static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(n), 0.95);
    const double phat = static_cast<double>(k) / n;
    for (double p : {w.low, w.high}) CHECK(std::fabs(phat - p) == Approx(z * std::sqrt(p * (1 - p) / n)).epsilon(1e-9));
    CHECK(w.low < phat);
    CHECK(w.high > phat);
  }
  const ProportionInterval all = wilson(10, 10, 0.95);
  CHECK(all.high == 1.0);
  CHECK(all.low == Approx(10.0 / (10.0 + z * z)).epsilon(1e-12));
}

TEST_CASE("the exact coverage of the 95% Wilson and Clopper-Pearson intervals is near and above 95%", "[interval]") {
  // Not a Monte Carlo check: sum Bin(n, p)(k) over the k whose interval contains p.
  for (double p : {0.05, 0.3, 0.5}) {
    for (int n : {50, 200}) {
      double wilson_cover = 0.0, exact_cover = 0.0;
      for (int k = 0; k <= n; ++k) {
        const auto w = wilson(static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(n), 0.95);
        const auto e = clopper_pearson(static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(n), 0.95);
        if (w.low <= p && p <= w.high) wilson_cover += binomial_pmf(k, n, p);
        if (e.low <= p && p <= e.high) exact_cover += binomial_pmf(k, n, p);
      }
      INFO("p = " << p << ", n = " << n);
      CHECK(wilson_cover > 0.92);
      CHECK(wilson_cover < 0.98);
      CHECK(exact_cover >= 0.95);
    }
  }
}

TEST_CASE("the normal-approximation mean interval is mean +- z s / sqrt(n)", "[interval]") {
  // Samples 1, 2, 3, 4: mean 2.5, sample variance 5/3.
  const MeanInterval m = normal_mean_interval(4, 10.0L, 30.0L, 0.95);
  const double half = two_sided_z(0.95) * std::sqrt(5.0 / 3.0 / 4.0);
  CHECK(m.has_interval);
  CHECK(m.mean == 2.5);
  CHECK(m.low == Approx(2.5 - half).epsilon(1e-12));
  CHECK(m.high == Approx(2.5 + half).epsilon(1e-12));
  const MeanInterval constant = normal_mean_interval(3, 6.0L, 12.0L, 0.95);
  CHECK(constant.low == 2.0);
  CHECK(constant.high == 2.0);
  CHECK_FALSE(normal_mean_interval(1, 7.0L, 49.0L, 0.95).has_interval);
  CHECK(std::isnan(normal_mean_interval(0, 0.0L, 0.0L, 0.95).mean));
}

TEST_CASE("the Hoeffding trial count is the smallest n with 2 exp(-2 n E^2) <= 1 - confidence", "[interval]") {
  CHECK(hoeffding_trials(0.01, 0.95) == 18445);  // ceil(ln(40) / 0.0002)
  for (double e : {0.4, 0.1, 0.01, 0.003}) {
    for (double c : {0.5, 0.9, 0.95, 0.999, 0.999999}) {
      const std::uint64_t n = hoeffding_trials(e, c);
      const double delta = 1.0 - c;
      INFO("E = " << e << ", confidence " << c << ", n = " << n);
      CHECK(2.0 * std::exp(-2.0 * static_cast<double>(n) * e * e) <= delta * (1 + 1e-12));
      CHECK(2.0 * std::exp(-2.0 * static_cast<double>(n - 1) * e * e) > delta);
      // The Wilson interval after n trials is never wider than E (z^2 <= 2 ln(2/delta)), nor is
      // the Clopper-Pearson interval on these cases.
      for (std::uint64_t k : {std::uint64_t{0}, std::uint64_t{1}, n / 3, n / 2, n}) {
        CHECK((wilson(k, n, c).high - wilson(k, n, c).low) / 2 <= e);
        CHECK((clopper_pearson(k, n, c).high - clopper_pearson(k, n, c).low) / 2 <= e);
      }
    }
  }
}

TEST_CASE("interval functions refuse impossible arguments with an input error", "[interval]") {
  CHECK_THROWS_AS(wilson(0, 0, 0.95), InputError);
  CHECK_THROWS_AS(wilson(5, 4, 0.95), InputError);
  CHECK_THROWS_AS(clopper_pearson(1, 4, 1.0), InputError);
  CHECK_THROWS_AS(clopper_pearson(1, 4, 0.0), InputError);
  CHECK_THROWS_AS(wilson(1, 4, std::nan("")), InputError);
  CHECK_THROWS_AS(hoeffding_trials(0.0, 0.95), InputError);
  CHECK_THROWS_AS(hoeffding_trials(0.01, 1.0), InputError);
  CHECK(parse_interval_method("wilson") == IntervalMethod::Wilson);
  CHECK(parse_interval_method("clopper-pearson") == IntervalMethod::ClopperPearson);
  CHECK_FALSE(parse_interval_method("wald"));
}
