// `mrsc crosscheck`: the exact analysis and a Monte Carlo run on the same model, compared like with
// like (trials cut at K rounds vs the exact P(... within K rounds)), with a verdict per quantity.
#pragma once

#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct CrosscheckOptions {
  AnalysisOptions analysis;       // the horizon is set to the Monte Carlo's max_rounds
  mc::SimulationOptions simulation;
};

// One quantity compared (named apart from Property.hpp's Comparison, the operator of a bound: one
// name for two types in one namespace is an ODR violation, found by a unity build).
struct CrosscheckComparison {
  std::string quantity;          // "p_success_within_K", "p_failure_within_K"
  double exact = 0.0;
  mc::ProportionInterval estimate;
  double z = 0.0;                // (estimate - exact) / sqrt(exact (1 - exact) / trials); 0 when both are 0 or 1
  bool agree = false;            // the interval covers the exact value
};

struct CrosscheckResult {
  AnalysisResult exact;
  mc::SimulationResult simulation;
  std::vector<CrosscheckComparison> comparisons;
  // A probability of the model below the smallest normal double: Monte Carlo (and a double solver)
  // read it as 0. The comparisons within K rounds move by less than about 1e-290 from it, far below
  // any interval; the exact side's values over all rounds are wrong unless --solver rational.
  std::optional<TinyProbability> tiny_probability;
  bool underflow() const { return tiny_probability.has_value() || exact.underflow; }
  bool agree() const;
};

CrosscheckResult crosscheck(const Model& model, const CrosscheckOptions& options);

}  // namespace mrsc
