// The default backend: components of the transient graph successors first, single states in closed
// form, small components by dense LU, larger ones by UMFPACK. Near-linear for task DAGs (Storm's
// "topological").
#pragma once

#include "mrsc/verifier/solver/ComponentSweep.hpp"
#include "mrsc/verifier/solver/LinearSolver.hpp"
#include "mrsc/verifier/solver/SolveSteps.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

// Keeps its components, sweep scratch and residual scratch between solves (one solver per chain serves
// the forward and the adjoint solve without allocating again); not for concurrent use.
class TopologicalSolver final : public LinearSolver {
public:
  explicit TopologicalSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "topological"; }
  // Kept as the residual's scratch when larger than the one it has (the adjoint's residual needs n
  // doubles).
  void lend_storage(std::vector<double>&& storage) override {
    if (storage.capacity() > residual_scratch_.capacity()) residual_scratch_ = std::move(storage);
  }

private:
  SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                  const Columns<double>& B, Columns<double>& X, bool transposed,
                  const CheckedSystem* checked) override;
  SolverOptions options_;
  SolveComponents components_;
  SweepWorkspace sweep_;
  std::vector<double> residual_scratch_;
};

}  // namespace mrsc::solver
