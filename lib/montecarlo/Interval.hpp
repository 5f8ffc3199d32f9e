// Confidence intervals for the Monte Carlo estimates: Wilson score and Clopper-Pearson for a
// proportion, the normal approximation for a mean, and the Hoeffding trial count behind --precision.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace mrsc::mc {

enum class IntervalMethod { Wilson, ClopperPearson };

std::string_view method_name(IntervalMethod method);  // "wilson", "clopper-pearson"
std::optional<IntervalMethod> parse_interval_method(std::string_view text);

// A two-sided interval for a binomial proportion k / n.
struct ProportionInterval {
  double estimate = 0.0;  // k / n
  double low = 0.0;
  double high = 0.0;
  double confidence = 0.0;
  IntervalMethod method = IntervalMethod::Wilson;
};

// Wilson (1927) score interval without continuity correction. Good coverage near the nominal level
// for every p, unlike the Wald interval; exactly 0 (1) at the lower (upper) end when k = 0 (k = n).
ProportionInterval wilson(std::uint64_t k, std::uint64_t n, double confidence);

// Clopper-Pearson (1934) "exact" interval from beta quantiles (Boost.Math): coverage >= nominal.
ProportionInterval clopper_pearson(std::uint64_t k, std::uint64_t n, double confidence);

ProportionInterval proportion_interval(IntervalMethod method, std::uint64_t k, std::uint64_t n, double confidence);

// A mean over `count` samples with the normal-approximation interval mean +- z * s / sqrt(count),
// s the sample standard deviation. No interval (has_interval false) for fewer than two samples.
struct MeanInterval {
  std::uint64_t count = 0;
  double mean = 0.0;  // NaN when count == 0
  double low = 0.0;
  double high = 0.0;
  double confidence = 0.0;
  bool has_interval = false;
};
inline constexpr std::string_view kMeanIntervalMethod = "normal approximation with the sample variance";

// From exact sums of the samples and of their squares.
MeanInterval normal_mean_interval(std::uint64_t count, long double sum, long double sum_squares, double confidence);

// z with P(|Z| <= z) = confidence for a standard normal Z.
double two_sided_z(double confidence);

// The number of trials n = ceil(ln(2 / delta) / (2 E^2)), delta = 1 - confidence, after which
// P(|estimate - p| >= E) <= delta for every p (Hoeffding 1963; Okamoto 1959). Fixed before the run,
// so stopping there keeps the guarantee, which "stop when the estimate settles" does not.
std::uint64_t hoeffding_trials(double half_width, double confidence);

}  // namespace mrsc::mc
