// Two independent methods must agree: the exact chain's P(success/failure within K rounds) against
// the Monte Carlo estimates of trials cut at K rounds, judged by the estimate's confidence interval.
#include "mrsc/verifier/analysis/Crosscheck.hpp"

#include <cmath>
#include <limits>

namespace mrsc {

bool CrosscheckResult::agree() const {
  for (const auto& c : comparisons)
    if (!c.agree) return false;
  return true;
}

namespace {

CrosscheckComparison compare(std::string quantity, double exact, const mc::ProportionInterval& est, std::uint64_t trials) {
  CrosscheckComparison c;
  c.quantity = std::move(quantity);
  c.exact = exact;
  c.estimate = est;
  double var = exact * (1.0 - exact) / static_cast<double>(trials);
  double diff = est.estimate - exact;
  if (var > 0) c.z = diff / std::sqrt(var);
  else c.z = std::fabs(diff) < 1e-15 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
  // Rounding in the exact value (~1e-12) must not flip a verdict at an interval's end.
  c.agree = est.low - 1e-12 <= exact && exact <= est.high + 1e-12;
  return c;
}

}  // namespace

CrosscheckResult crosscheck(const Model& model, const CrosscheckOptions& options) {
  mc::validate(options.simulation);
  CrosscheckResult r;
  AnalysisOptions a = options.analysis;
  a.horizon = options.simulation.max_rounds;
  r.exact = analyze(model, a);
  r.simulation = mc::simulate(model, options.simulation);
  r.tiny_probability = first_tiny_probability(model);
  const std::string k = std::to_string(options.simulation.max_rounds);
  r.comparisons.push_back(compare("P(success within " + k + " rounds)", r.exact.horizon->p_success.value, r.simulation.p_success, r.simulation.trials));
  r.comparisons.push_back(compare("P(failure within " + k + " rounds)", r.exact.horizon->p_failure.value, r.simulation.p_failure, r.simulation.trials));
  return r;
}

}  // namespace mrsc
