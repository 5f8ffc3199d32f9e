// `mrsc analyze --parametric NAME...`: P(success) and P(failure) as exact rational functions of
// named model parameters, by state elimination over the chain built in RatFun (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <gmpxx.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mrsc {

// The default --max-states of a parametric analysis: every chain entry is a rational function, and
// elimination fills a component's block densely, so chains far beyond this take minutes to hours.
inline constexpr std::uint64_t kParametricMaxStates = 5000;

struct ParametricOptions {
  std::vector<std::string> parameters;  // the names kept as symbols, in this order
  BuildOptions build;                   // its max_states is the limit (kParametricMaxStates by default)
  bool check = true;                    // compare with the rational solver at the current point
  ParametricOptions() { build.max_states = kParametricMaxStates; }
};

struct ParametricResult {
  RatFunParameters parameters;        // names of every model parameter, the current point, the free ones
  RatFun p_success, p_failure;        // functions of the free parameters
  std::vector<mpq_class> point;       // the free parameters' current values
  mpq_class p_success_at_point, p_failure_at_point;  // the functions evaluated exactly there
  bool checked = false;               // they equal the rational solver's (else AnalysisError was thrown)
  int states = 0, components = 0, largest_component = 0;
  std::int64_t transitions = 0;
  double build_seconds = 0.0, solve_seconds = 0.0, check_seconds = 0.0;
};

// The free parameters of `names` in the model: every parameter's name and current value, and the
// indices of those named. Throws InputError (exit 2) for a name the model does not declare, listing
// the declared ones, for a repeated name, or for a probability that depends on a named parameter and
// is 0 or 1 at the current point (there the chain has fewer transitions than next to it, so one
// function could not describe P(success) around it). An expression that is identically constant in
// the named parameters (its normal form is a number, as (1 - p) + p) does not depend on them.
RatFunParameters parametric_parameters(const Model& model, const std::vector<std::string>& names);

// The chain in rational functions of the named parameters (the other parameters at their values).
AbsorbingChain<RatFun> build_parametric_chain(const Model& model, const ParametricOptions& options, RatFunParameters& parameters);

// x = P(absorbed in success | start) and the same for failure, by elimination in the order of the
// strongly connected components (successors first): a single state in closed form
// x_i = (b_i + Σ_{j≠i} Q_ij x_j) / (exit_i + Σ_{j≠i} Q_ij), a larger component by Gaussian
// elimination over the field of rational functions; a closed class gives 0. Polls `stop` per component.
struct ParametricSolution {
  RatFun p_success, p_failure;
  int components = 0, largest_component = 0;
};
ParametricSolution solve_parametric(const AbsorbingChain<RatFun>& chain, const StopCondition* stop);

// Builds, solves and checks: the functions evaluated exactly at the current point must equal the
// rational solver's P(success) and P(failure) there, else AnalysisError (an internal check).
ParametricResult parametric_analysis(const Model& model, const ParametricOptions& options);

}  // namespace mrsc
