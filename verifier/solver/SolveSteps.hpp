// The steps every double backend runs before and after its own work: check the input, refuse a
// singular system (closed class), then measure the residual and refuse an answer above the limit.
#pragma once

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace mrsc::solver {

// The components a solve works with and the storage to find them in; a backend keeps one between
// solves, since touching fresh pages costs more here than the search itself.
struct SolveComponents {
  SccResult found;           // filled when the caller gave none
  SccWorkspace workspace;    // the search's scratch
  const SccResult* used = nullptr;  // the caller's components, or &found
};

// A system (Q, exit, its components) that passed every check a solve makes of it: the input check,
// the exact check that the components are Q's, and the closed-class test. Solves of it
// (LinearSolver::solve(const CheckedSystem&, ...)) check only their right-hand sides, so that
// analyze's forward and adjoint solves do not check one million transitions twice. Made only by
// check_system; it views its arguments, which must outlive it unchanged.
class CheckedSystem {
public:
  const CsrView<double>& Q() const { return Q_; }
  const std::vector<double>& exit() const { return *exit_; }
  const SccResult& components() const { return *components_; }
  // A's diagonal, A_ii = exit_i + Σ_{j≠i} Q_ij, bit for bit system_diagonal's (SparseSystem.hpp):
  // summed by the check's pass over Q anyway, and kept so that the adjoint sweep and its residual
  // need not sum each row again (a chain of dependent additions, the limit of those passes).
  const std::vector<double>& diagonal() const { return diagonal_; }

private:
  CheckedSystem(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& components,
                std::vector<double> diagonal)
      : Q_(Q), exit_(&exit), components_(&components), diagonal_(std::move(diagonal)) {}
  friend std::variant<CheckedSystem, SolveResult> check_system(const CsrView<double>&, const std::vector<double>&,
                                                               const SccResult&, const SolverOptions&);
  CsrView<double> Q_;
  const std::vector<double>* exit_;
  const SccResult* components_;
  std::vector<double> diagonal_;
};

// The checks of check_before_solve on a system with its components given, once for every solve of
// it: the CheckedSystem, or the InvalidInput or Singular result every solve of it would give.
std::variant<CheckedSystem, SolveResult> check_system(const CsrView<double>& Q, const std::vector<double>& exit,
                                                      const SccResult& components, const SolverOptions& options);

// InvalidInput or Singular (with X cleared) when the system cannot be solved, else nullopt, with
// components.used pointing to Q's components: `given` after an exact check that they are Q's
// (components_misfit: a misfit is InvalidInput), or, when given is null, found here.
std::optional<SolveResult> check_before_solve(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& B, const SolverOptions& options,
                                              const SccResult* given, SolveComponents& components,
                                              Columns<double>& X);
// The same for a CheckedSystem: the residual limit and the right-hand sides only.
std::optional<SolveResult> check_before_solve(const CheckedSystem& system, const Columns<double>& B,
                                              const SolverOptions& options, SolveComponents& components,
                                              Columns<double>& X);
// What a backend calls: the second form when the system was checked already (checked not null, and
// then Q, exit and given are its own), else the first.
inline std::optional<SolveResult> check_before_solve(const CsrView<double>& Q, const std::vector<double>& exit,
                                                     const Columns<double>& B, const SolverOptions& options,
                                                     const SccResult* given, const CheckedSystem* checked,
                                                     SolveComponents& components, Columns<double>& X) {
  return checked ? check_before_solve(*checked, B, options, components, X)
                 : check_before_solve(Q, exit, B, options, given, components, X);
}

// The result of a backend's attempt: measures ‖A X − B‖∞ (transposed: ‖Aᵀ X − B‖∞) and turns
// Converged into ResidualTooLarge when it exceeds options.residual_limit or is not finite.
// scratch is storage the measurement may use (kept by the backend between solves).
SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options);
SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options, std::vector<double>& scratch,
                         const double* diagonal = nullptr);
// The verdict of finish_solve on a residual measured already, by residual_inf's arithmetic on the
// final X (the forward component sweep measures it row by row as it solves, ComponentSweep.hpp),
// for a status other than Singular and InvalidInput.
SolveResult finish_measured_solve(SolveStatus status, std::string detail, long iterations, double residual,
                                  const SolverOptions& options);

}  // namespace mrsc::solver
