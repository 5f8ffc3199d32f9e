// The default backend: components of the transient graph successors first, single states in closed
// form, each larger component by its own UMFPACK LU. Near-linear for task DAGs (Storm's "topological").
#pragma once

#include "verifier/solver/LinearSolver.hpp"
#include "verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

class TopologicalSolver final : public LinearSolver {
public:
  explicit TopologicalSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "topological"; }
  SolveResult solve(const CsrMatrix<double>& Q, const std::vector<double>& exit, const Columns<double>& B,
                    Columns<double>& X) override;
  SolveResult solve_transposed(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                               const Columns<double>& C, Columns<double>& Y) override;

private:
  SolveResult run(const CsrMatrix<double>& Q, const std::vector<double>& exit, const Columns<double>& B,
                  Columns<double>& X, bool transposed) const;
  SolverOptions options_;
};

}  // namespace mrsc::solver
