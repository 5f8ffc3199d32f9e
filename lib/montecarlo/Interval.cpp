// The interval formulas of Interval.hpp. Boost.Math supplies the normal and beta quantiles;
// its errors (no convergence) become AnalysisError, never a silent approximation.
#include "mrsc/montecarlo/Interval.hpp"

#include "mrsc/model/Errors.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/special_functions/beta.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrsc::mc {
namespace {

void check_arguments(std::uint64_t k, std::uint64_t n, double confidence) {
  if (n == 0) throw InputError("a confidence interval needs at least one trial");
  if (k > n) throw InputError("a proportion needs k <= n, got k = " + std::to_string(k) + ", n = " + std::to_string(n));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("the confidence level must lie strictly between 0 and 1, got " + std::to_string(confidence));
}

// The p-quantile of Beta(a, b).
double beta_quantile(double a, double b, double p) {
  try {
    return boost::math::ibeta_inv(a, b, p);
  } catch (const std::exception& e) {
    throw AnalysisError(std::string("Clopper-Pearson interval: the beta quantile failed: ") + e.what());
  }
}

}  // namespace

std::string_view method_name(IntervalMethod method) {
  switch (method) {
    case IntervalMethod::Wilson: return "wilson";
    case IntervalMethod::ClopperPearson: return "clopper-pearson";
  }
  return "?";
}

std::optional<IntervalMethod> parse_interval_method(std::string_view text) {
  if (text == "wilson") return IntervalMethod::Wilson;
  if (text == "clopper-pearson") return IntervalMethod::ClopperPearson;
  return std::nullopt;
}

double two_sided_z(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("the confidence level must lie strictly between 0 and 1, got " + std::to_string(confidence));
  boost::math::normal_distribution<double> standard;
  return boost::math::quantile(standard, 0.5 + confidence / 2.0);
}

ProportionInterval wilson(std::uint64_t k, std::uint64_t n, double confidence) {
  check_arguments(k, n, confidence);
  const double z = two_sided_z(confidence);
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2n = z * z / nn;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / nn + z2n / (4.0 * nn));
  ProportionInterval r;
  r.estimate = p;
  r.confidence = confidence;
  r.method = IntervalMethod::Wilson;
  // The formula gives 0 (1) at k = 0 (k = n) up to rounding; state it exactly.
  r.low = k == 0 ? 0.0 : std::clamp(centre - half, 0.0, p);
  r.high = k == n ? 1.0 : std::clamp(centre + half, p, 1.0);
  return r;
}

ProportionInterval clopper_pearson(std::uint64_t k, std::uint64_t n, double confidence) {
  check_arguments(k, n, confidence);
  const double alpha = 1.0 - confidence;
  const double kk = static_cast<double>(k);
  const double nn = static_cast<double>(n);
  ProportionInterval r;
  r.estimate = kk / nn;
  r.confidence = confidence;
  r.method = IntervalMethod::ClopperPearson;
  // low: P(Bin(n, low) >= k) = alpha/2, i.e. the alpha/2 quantile of Beta(k, n - k + 1);
  // high: P(Bin(n, high) <= k) = alpha/2, i.e. the 1 - alpha/2 quantile of Beta(k + 1, n - k).
  r.low = k == 0 ? 0.0 : beta_quantile(kk, nn - kk + 1.0, alpha / 2.0);
  r.high = k == n ? 1.0 : beta_quantile(kk + 1.0, nn - kk, 1.0 - alpha / 2.0);
  return r;
}

ProportionInterval proportion_interval(IntervalMethod method, std::uint64_t k, std::uint64_t n, double confidence) {
  switch (method) {
    case IntervalMethod::Wilson: return wilson(k, n, confidence);
    case IntervalMethod::ClopperPearson: return clopper_pearson(k, n, confidence);
  }
  throw InputError("unknown interval method");
}

MeanInterval normal_mean_interval(std::uint64_t count, long double sum, long double sum_squares, double confidence) {
  MeanInterval r;
  r.count = count;
  r.confidence = confidence;
  if (count == 0) {
    r.mean = r.low = r.high = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const long double n = static_cast<long double>(count);
  const long double mean = sum / n;
  r.mean = static_cast<double>(mean);
  if (count < 2) {
    r.low = r.high = r.mean;
    return r;
  }
  long double variance = (sum_squares - sum * mean) / (n - 1.0L);
  if (variance < 0.0L) variance = 0.0L;  // rounding when every sample is equal
  const long double half = static_cast<long double>(two_sided_z(confidence)) * std::sqrt(variance / n);
  r.low = static_cast<double>(mean - half);
  r.high = static_cast<double>(mean + half);
  r.has_interval = true;
  return r;
}

std::uint64_t hoeffding_trials(double half_width, double confidence) {
  if (!(half_width > 0.0 && half_width < 1.0))
    throw InputError("the precision (interval half-width) must lie strictly between 0 and 1, got " + std::to_string(half_width));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("the confidence level must lie strictly between 0 and 1, got " + std::to_string(confidence));
  const long double delta = 1.0L - static_cast<long double>(confidence);
  const long double e = half_width;
  const long double n = std::ceil(std::log(2.0L / delta) / (2.0L * e * e));
  if (!(n < 1.8e19L)) throw InputError("--precision " + std::to_string(half_width) + " needs more trials than fit in 64 bits");
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n));
}

}  // namespace mrsc::mc
