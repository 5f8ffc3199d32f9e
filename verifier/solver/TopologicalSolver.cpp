// The topological backend: the shared component sweep with UMFPACK for the larger components.
// See TopologicalSolver.hpp and TopologicalSweep.hpp.
#include "verifier/solver/TopologicalSolver.hpp"

#include "verifier/solver/SolveSteps.hpp"
#include "verifier/solver/TopologicalSweep.hpp"
#include "verifier/solver/Umfpack.hpp"

namespace mrsc::solver {

namespace {
SolveStatus umfpack_block(const CsrMatrix<double>& A, Columns<double>& rhs, bool transposed, std::string& why) {
  const UmfpackLu lu(A);
  if (lu.status() != SolveStatus::Converged) {
    why = lu.detail() + " on a component of " + std::to_string(A.n) + " states";
    return lu.status();
  }
  std::vector<double> x(A.n);
  for (auto& b : rhs) {
    if (const SolveStatus status = lu.solve(b.data(), x.data(), transposed); status != SolveStatus::Converged) {
      why = "UMFPACK could not solve on a component of " + std::to_string(A.n) + " states";
      return status;
    }
    b.swap(x);
  }
  return SolveStatus::Converged;
}
}  // namespace

SolveResult TopologicalSolver::run(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                   const Columns<double>& B, Columns<double>& X, bool transposed) const {
  SccResult scc;
  if (auto refused = check_before_solve(Q, exit, B, options_, scc, X)) return *refused;
  std::string why;
  const SolveStatus status = topological_sweep(Q, exit, scc, B, X, transposed, umfpack_block, why, options_.stop);
  return finish_solve(status, status == SolveStatus::Converged ? describe_sweep(scc, "UMFPACK") : why, 0, Q,
                      exit, B, X, transposed, options_);
}

SolveResult TopologicalSolver::solve(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                     const Columns<double>& B, Columns<double>& X) {
  return run(Q, exit, B, X, false);
}

SolveResult TopologicalSolver::solve_transposed(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                                const Columns<double>& C, Columns<double>& Y) {
  return run(Q, exit, C, Y, true);
}

}  // namespace mrsc::solver
