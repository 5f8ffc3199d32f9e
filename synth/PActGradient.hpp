// Method 4 beyond the dissertation: the PAct-NoIS-NoComm probabilities by a bound-constrained gradient
// optimizer (NLopt L-BFGS, or MMA with the E[rounds] constraint) on the exact gradient, multi-start.
#pragma once

#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Synthesize.hpp"

#include <vector>

namespace mrsc::synth {

SynthesisResult synthesize_pact_gradient(const Model& model, const SynthOptions& options, Evaluator& evaluator);

// What the optimizer maximises at theta (the baseline rules' probabilities, in baseline order): the
// logarithm of the objective (P(success) or P(success within K)), its gradient, and the constraint
// (E[rounds] - T) / T with its gradient when there is one. Exposed for the finite-difference test.
struct GradientPoint {
  double objective = 0.0;        // P(success) or P(within K) at theta
  double log_objective = 0.0;    // log(objective), kDeadLog when objective is 0
  std::vector<double> d_log;     // d log(objective) / d theta (0 when objective is 0)
  std::vector<double> d_objective;
  std::optional<double> expected_rounds;
  double constraint = 0.0;       // (E - T) / T, Objective::kInfeasible when E is infinite; 0 without a constraint
  std::vector<double> d_constraint;
};
inline constexpr double kDeadLog = -1000.0;

GradientPoint gradient_point(const Model& model, const std::vector<ActRule>& rules, const std::vector<double>& theta,
                             const Objective& objective, std::uint64_t max_states, const StopCondition* stop = nullptr);

}  // namespace mrsc::synth
