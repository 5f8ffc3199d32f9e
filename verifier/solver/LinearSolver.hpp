// The one interface of the double-precision solvers of (I − Q) x = b; make_solver (SolverFactory.hpp)
// picks the backend. The exact rational interface is RationalSolver.hpp.
#pragma once

#include "verifier/solver/SolveResult.hpp"
#include "verifier/solver/SparseSystem.hpp"

#include <string_view>
#include <vector>

namespace mrsc::solver {

class LinearSolver {
public:
  virtual ~LinearSolver() = default;

  // The backend's command-line name ("topological", "lu", "iterative", "rational").
  virtual std::string_view name() const = 0;

  // Solves A X = B with A = I − Q (diagonal from exit, SparseSystem.hpp), one column per right-hand
  // side: for absorption probabilities, expected times, ... . X gets B's shape. Its values are the
  // answer only when the result is Converged; after NotConverged or ResidualTooLarge X holds the
  // rejected attempt (to inspect, never to use), after Singular or InvalidInput X is empty.
  virtual SolveResult solve(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                            const Columns<double>& B, Columns<double>& X) = 0;

  // Solves Aᵀ Y = C, the adjoint system: with C = e_start, Y holds the expected number of visits to
  // every transient state. Same conventions as solve().
  virtual SolveResult solve_transposed(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                       const Columns<double>& C, Columns<double>& Y) = 0;
};

}  // namespace mrsc::solver
