// The lu backend: one UMFPACK LU of the whole of I − Q, ignoring its component structure. A direct
// reference for the topological backend, and the faster one when a single component holds most states.
#pragma once

#include "verifier/solver/LinearSolver.hpp"
#include "verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

class LuSolver final : public LinearSolver {
public:
  explicit LuSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "lu"; }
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
