// What the probabilistic method maximises (Section 4.2.5.5, the trade-off between correctness and
// time): P(success), or P(success within K rounds), optionally subject to E[rounds] <= T.
#pragma once

#include "mrsc/synth/Evaluator.hpp"

#include <optional>
#include <string>

namespace mrsc::synth {

struct Objective {
  enum class Kind { Success, Within };
  Kind kind = Kind::Success;
  long horizon = 0;                           // Within: K
  std::optional<double> max_expected_rounds;  // the constraint E[rounds] <= T, if any

  std::string describe() const;  // "P(success)", "P(success within 20 rounds) subject to E[rounds] <= 50"
  // The evaluator options this objective needs (a horizon for Within).
  void configure(EvaluatorOptions& options) const;

  double value(const Evaluation& e) const;      // P(success) or P(success within K)
  // How far the constraint is violated, relative to T: 0 when E[rounds] <= T (or no constraint),
  // (E - T) / T above it, kInfeasible when E[rounds] is infinite.
  double violation(const Evaluation& e) const;
  // Deb's feasibility rule as one number: value when feasible (in [0, 1]), else -violation (< 0), so a
  // feasible candidate always beats an infeasible one and infeasible ones are ranked by violation.
  double fitness(const Evaluation& e) const;

  static constexpr double kInfeasible = 1e6;
};

}  // namespace mrsc::synth
