// The steps every double backend runs before and after its own work: check the input, refuse a
// singular system (closed class), then measure the residual and refuse an answer above the limit.
#pragma once

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mrsc::solver {

// The components a solve works with and the storage to find them in; a backend keeps one between
// solves, since touching fresh pages costs more here than the search itself.
struct SolveComponents {
  SccResult found;           // filled when the caller gave none
  SccWorkspace workspace;    // the search's scratch
  const SccResult* used = nullptr;  // the caller's components, or &found
};

// InvalidInput or Singular (with X cleared) when the system cannot be solved, else nullopt, with
// components.used pointing to Q's components: `given` after an exact check that they are Q's
// (components_misfit: a misfit is InvalidInput), or, when given is null, found here.
std::optional<SolveResult> check_before_solve(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& B, const SolverOptions& options,
                                              const SccResult* given, SolveComponents& components,
                                              Columns<double>& X);

// The result of a backend's attempt: measures ‖A X − B‖∞ (transposed: ‖Aᵀ X − B‖∞) and turns
// Converged into ResidualTooLarge when it exceeds options.residual_limit or is not finite.
// scratch is storage the measurement may use (kept by the backend between solves).
SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options);
SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options, std::vector<double>& scratch);

}  // namespace mrsc::solver
