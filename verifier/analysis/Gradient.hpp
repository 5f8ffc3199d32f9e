// Exact gradients of P(success), E[rounds] and P(success within K rounds) with respect to rule
// probabilities: dP/dtheta = v^T (dQ/dtheta h + db/dtheta), one forward and one adjoint solve.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <optional>
#include <vector>

namespace mrsc {

// A rule whose probability is a parameter.
struct RuleRef {
  enum class Kind { IState, Comm, Act };
  Kind kind = Kind::Act;
  int index = 0;  // into the controller's list of that kind
};

struct GradientOptions {
  solver::SolverOptions solver;  // a double solver
  BuildOptions build;
  std::optional<long> horizon;   // also P(success within K rounds) and its gradient
};

struct GradientResult {
  double p_success = 0.0;
  std::vector<double> d_success;                 // one per parameter
  std::optional<double> expected_rounds;         // absent when infinite (P(stuck) > 0)
  std::vector<double> d_expected_rounds;         // empty when expected_rounds is absent
  std::optional<double> p_within;                // with a horizon
  std::vector<double> d_within;
  int states = 0;
};

// Evaluates the model's controller as it is (the parameters at their current values) and the
// derivatives with respect to each listed rule's probability. The chain is built with dual numbers
// (verifier/chain/Dual.hpp), so dQ/dtheta and db/dtheta are exact; so is the contraction.
GradientResult success_gradient(const Model& model, const std::vector<RuleRef>& parameters, const GradientOptions& options);

}  // namespace mrsc
