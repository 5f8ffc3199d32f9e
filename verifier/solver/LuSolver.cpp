// The lu backend: I − Q assembled once (sorted CSR), factorized by UMFPACK, solved per column.
// See LuSolver.hpp.
#include "mrsc/verifier/solver/LuSolver.hpp"

#include "mrsc/verifier/solver/SolveSteps.hpp"
#include "mrsc/verifier/solver/SystemBlock.hpp"
#include "mrsc/verifier/solver/Umfpack.hpp"

#include <cstdio>
#include <numeric>

namespace mrsc::solver {

SolveResult LuSolver::run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                          const Columns<double>& B, Columns<double>& X, bool transposed, const CheckedSystem* checked) {
  SolveComponents found;
  if (auto refused = check_before_solve(Q, exit, B, options_, components, checked, found, X)) return *refused;
  X.assign(B.size(), std::vector<double>(Q.n, 0.0));
  if (Q.n == 0) return finish_solve(SolveStatus::Converged, "empty system", 0, Q, exit, B, X, transposed, options_);

  std::vector<int> all(Q.n);
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> local(Q.n, -1);
  const UmfpackLu lu(system_block(Q, exit, all, local));
  if (lu.status() != SolveStatus::Converged)
    return finish_solve(lu.status(), lu.detail(), 0, Q, exit, B, X, transposed, options_);
  for (std::size_t r = 0; r < B.size(); ++r)
    if (const SolveStatus status = lu.solve(B[r].data(), X[r].data(), transposed); status != SolveStatus::Converged)
      return finish_solve(status, "UMFPACK could not solve", 0, Q, exit, B, X, transposed, options_);

  char detail[96];
  std::snprintf(detail, sizeof detail, "one UMFPACK LU of %d states (reciprocal condition estimate %.2g)", Q.n,
                lu.rcond());
  return finish_solve(SolveStatus::Converged, detail, 0, Q, exit, B, X, transposed, options_);
}

}  // namespace mrsc::solver
