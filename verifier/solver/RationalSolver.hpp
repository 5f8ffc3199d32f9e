// The exact backend: (I − Q) x = b in rational arithmetic (GMP), single states in closed form and larger
// components by SLIP_LU, every answer verified to satisfy A x − b = 0 exactly (docs/exact-analysis.md).
#pragma once

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <gmpxx.h>

#include <vector>

namespace mrsc::solver {

// Its own interface, since rationals do not fit LinearSolver; make_solver(kind = rational) wraps it for
// double input (RationalDoubleSolver.hpp). Of the options it uses row_sum_tolerance (set it to 0 to
// require Σ_j Q_ij + exit_i = 1 exactly). Not for concurrent use with GMP work in other threads.
class RationalSolver {
public:
  explicit RationalSolver(const SolverOptions& options = {}) : options_(options) {}

  // As LinearSolver::solve, exactly: Converged means A X − B = 0 was verified in rationals (exact =
  // true, residual = 0). Any other outcome of the check would be ResidualTooLarge; it is a bug.
  SolveResult solve(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                    const Columns<mpq_class>& B, Columns<mpq_class>& X) const;
  // Aᵀ Y = C exactly (expected visits with C = e_start).
  SolveResult solve_transposed(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                               const Columns<mpq_class>& C, Columns<mpq_class>& Y) const;
  // The same with Q's components known to the caller, as LinearSolver's overloads: checked exactly
  // (components_misfit), a misfit is InvalidInput.
  SolveResult solve(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit, const SccResult& components,
                    const Columns<mpq_class>& B, Columns<mpq_class>& X) const;
  SolveResult solve_transposed(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                               const SccResult& components, const Columns<mpq_class>& C,
                               Columns<mpq_class>& Y) const;

private:
  SolveResult run(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit, const SccResult* components,
                  const Columns<mpq_class>& B, Columns<mpq_class>& X, bool transposed) const;
  SolverOptions options_;
};

}  // namespace mrsc::solver
