// The topological backend: input check, components (given or found), the component sweep, the
// residual verdict. See TopologicalSolver.hpp and ComponentSweep.hpp.
#include "mrsc/verifier/solver/TopologicalSolver.hpp"

namespace mrsc::solver {

SolveResult TopologicalSolver::run(const CsrView<double>& Q, const std::vector<double>& exit,
                                   const SccResult* components, const Columns<double>& B, Columns<double>& X,
                                   bool transposed, const CheckedSystem* checked) {
  if (auto refused = check_before_solve(Q, exit, B, options_, components, checked, components_, X)) return *refused;
  std::string why;
  SweepCounts counts;
  // Forward, the sweep measures the residual as it solves (every value a row reads is final then):
  // the same value as finish_solve's pass over Q after it, without that pass.
  // A checked system knows A's diagonal (CheckedSystem): the adjoint sweep and its residual take it.
  double residual = 0.0;
  const double* diagonal = checked ? checked->diagonal().data() : nullptr;
  const SolveStatus status = component_sweep(Q, exit, *components_.used, B, X, transposed, sweep_, counts, why,
                                             options_.stop, transposed ? nullptr : &residual, diagonal);
  if (!transposed && status == SolveStatus::Converged)
    return finish_measured_solve(status, describe_sweep(counts), 0, residual, options_);
  return finish_solve(status, status == SolveStatus::Converged ? describe_sweep(counts) : why, 0, Q, exit, B, X,
                      transposed, options_, residual_scratch_, diagonal);
}

}  // namespace mrsc::solver
