// The iterative backend: Gauss-Seidel sweeps on A = I - Q (or its transpose) until the residual
// ‖A x − b‖∞ ≤ tolerance · max(1, ‖b‖∞); missing it within the sweep limit is NotConverged.
#pragma once

#include "mrsc/verifier/solver/LinearSolver.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

// Why Gauss-Seidel: A is a nonsingular M-matrix (diagonally dominant Z-matrix without closed classes,
// Components.hpp), for which Gauss-Seidel converges from any start, monotonically from x = 0 for
// b >= 0 (the value iteration of probabilistic model checkers). Self-loops are divided out exactly,
// so a state that stays with probability 1 − 1e-15 costs nothing; slow convergence comes only from
// cycles through several states with little exit, and then the sweep limit reports it honestly.
class IterativeSolver final : public LinearSolver {
public:
  explicit IterativeSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "iterative"; }

private:
  SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                  const Columns<double>& B, Columns<double>& X, bool transposed,
                  const CheckedSystem* checked) override;
  SolverOptions options_;
};

}  // namespace mrsc::solver
