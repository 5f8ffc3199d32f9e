// The steps every double backend runs before and after its own work: check the input, refuse a
// singular system (closed class), then measure the residual and refuse an answer above the limit.
#pragma once

#include "verifier/solver/Components.hpp"
#include "verifier/solver/SolveResult.hpp"
#include "verifier/solver/SolverOptions.hpp"
#include "verifier/solver/SparseSystem.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mrsc::solver {

// InvalidInput or Singular (with X cleared) when the system cannot be solved, else nullopt; scc
// receives the components of Q, which the topological backend reuses.
std::optional<SolveResult> check_before_solve(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& B, const SolverOptions& options,
                                              SccResult& scc, Columns<double>& X);

// The result of a backend's attempt: measures ‖A X − B‖∞ (transposed: ‖Aᵀ X − B‖∞) and turns
// Converged into ResidualTooLarge when it exceeds options.residual_limit or is not finite.
SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrMatrix<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options);

}  // namespace mrsc::solver
