// The lu backend: one UMFPACK LU of the whole of I − Q, ignoring its component structure. A direct
// reference for the topological backend, and the faster one when a single component holds most states.
#pragma once

#include "mrsc/verifier/solver/LinearSolver.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

namespace mrsc::solver {

class LuSolver final : public LinearSolver {
public:
  explicit LuSolver(const SolverOptions& options) : options_(options) {}

  std::string_view name() const override { return "lu"; }

private:
  SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                  const Columns<double>& B, Columns<double>& X, bool transposed,
                  const CheckedSystem* checked) override;
  SolverOptions options_;
};

}  // namespace mrsc::solver
