// The rational backend behind the double interface (--solver rational with double input): the doubles
// are taken as the exact rationals they are, solved exactly, and the answer rounded to nearest.
#pragma once

#include "mrsc/verifier/solver/LinearSolver.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

class RationalDoubleSolver final : public LinearSolver {
public:
  explicit RationalDoubleSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "rational"; }
  // exact = true in the result means the rational solution was verified exactly before rounding;
  // residual is that of the rounded doubles, checked against options.residual_limit like any backend.

private:
  SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                  const Columns<double>& B, Columns<double>& X, bool transposed,
                  const CheckedSystem* checked) override;
  SolverOptions options_;
};

}  // namespace mrsc::solver
