// The exact backend: the shared component sweep in mpq_class with SLIP_LU for larger components, then
// an exact residual check. See RationalSolver.hpp.
#include "mrsc/verifier/solver/RationalSolver.hpp"

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SlipLu.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"
#include "mrsc/verifier/solver/TopologicalSweep.hpp"

namespace mrsc::solver {

SolveResult RationalSolver::run(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                                const SccResult* components, const Columns<mpq_class>& B, Columns<mpq_class>& X,
                                bool transposed) const {
  if (auto problem = find_input_problem(Q, exit, B, options_.row_sum_tolerance)) {
    X.clear();
    return SolveResult{SolveStatus::InvalidInput, 0.0, 0, *problem};
  }
  SccResult found;
  if (components) {
    if (auto misfit = components_misfit(Q, *components)) {
      X.clear();
      return SolveResult{SolveStatus::InvalidInput, 0.0, 0, "the components given are wrong: " + *misfit};
    }
  } else {
    found = transient_components(Q);
  }
  const SccResult& scc = components ? *components : found;
  if (const int c = find_closed_component(Q, exit, scc); c >= 0) {
    X.clear();
    return SolveResult{SolveStatus::Singular, 0.0, 0,
                       "I - Q is singular: " + describe_component(scc, c) +
                           " never leave (exit 0 and no transition out): a closed class, not transient"};
  }

  std::string why;
  const SolveStatus status = topological_sweep(Q, exit, scc, B, X, transposed, slip_solve, why, options_.stop);
  if (status == SolveStatus::Singular || status == SolveStatus::InvalidInput) X.clear();
  if (status != SolveStatus::Converged) return SolveResult{status, 0.0, 0, why};

  // The exact check: independent of how X was found, A X − B is computed in rationals.
  const mpq_class residual = residual_inf(Q, exit, X, B, transposed);
  SolveResult result{SolveStatus::Converged, residual.get_d(), 0, describe_sweep(scc, "SLIP_LU")};
  if (sgn(residual) == 0) {
    result.exact = true;
    result.detail += "; A x - b = 0 verified exactly";
  } else {
    result.status = SolveStatus::ResidualTooLarge;
    result.detail += "; the exact residual is not 0 but " + residual.get_str() + " (a bug)";
  }
  return result;
}

SolveResult RationalSolver::solve(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                                  const Columns<mpq_class>& B, Columns<mpq_class>& X) const {
  return run(Q, exit, nullptr, B, X, false);
}

SolveResult RationalSolver::solve(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                                  const SccResult& components, const Columns<mpq_class>& B,
                                  Columns<mpq_class>& X) const {
  return run(Q, exit, &components, B, X, false);
}

SolveResult RationalSolver::solve_transposed(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                                             const Columns<mpq_class>& C, Columns<mpq_class>& Y) const {
  return run(Q, exit, nullptr, C, Y, true);
}

SolveResult RationalSolver::solve_transposed(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                                             const SccResult& components, const Columns<mpq_class>& C,
                                             Columns<mpq_class>& Y) const {
  return run(Q, exit, &components, C, Y, true);
}

}  // namespace mrsc::solver
