// The one interface of the double-precision solvers of (I − Q) x = b; make_solver (SolverFactory.hpp)
// picks the backend. The exact rational interface is RationalSolver.hpp.
#pragma once

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SolveSteps.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <string_view>
#include <vector>

namespace mrsc::solver {

class LinearSolver {
public:
  virtual ~LinearSolver() = default;

  // The backend's command-line name ("topological", "lu", "iterative", "rational").
  virtual std::string_view name() const = 0;

  // Solves A X = B with A = I − Q (diagonal from exit, SparseSystem.hpp), one column per right-hand
  // side: for absorption probabilities, expected times, ... . X gets B's shape. Its values are the
  // answer only when the result is Converged; after NotConverged or ResidualTooLarge X holds the
  // rejected attempt (to inspect, never to use), after Singular or InvalidInput X is empty.
  SolveResult solve(const CsrMatrix<double>& Q, const std::vector<double>& exit, const Columns<double>& B,
                    Columns<double>& X) {
    return checked(Q, exit, nullptr, B, X, false);
  }

  // Solves Aᵀ Y = C, the adjoint system: with C = e_start, Y holds the expected number of visits to
  // every transient state. Same conventions as solve().
  SolveResult solve_transposed(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                               const Columns<double>& C, Columns<double>& Y) {
    return checked(Q, exit, nullptr, C, Y, true);
  }

  // The same two solves with the components of Q already known to the caller (the chain's closed-class
  // search finds them, TransientSystem.hpp), so that one search serves every solve of a chain instead
  // of one per solve. They must be Q's components in a successors-first numbering (Components.hpp);
  // they are checked exactly (components_misfit), and a misfit is InvalidInput, never a wrong answer.
  SolveResult solve(const CsrMatrix<double>& Q, const std::vector<double>& exit, const SccResult& components,
                    const Columns<double>& B, Columns<double>& X) {
    return checked(Q, exit, &components, B, X, false);
  }
  SolveResult solve_transposed(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                               const SccResult& components, const Columns<double>& C, Columns<double>& Y) {
    return checked(Q, exit, &components, C, Y, true);
  }

  // The same on a matrix the caller does not own (the chain's own transitions, TransientSystem.hpp),
  // whose arrays have the sizes its offsets say (CsrView); everything else is checked as above.
  SolveResult solve(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& components,
                    const Columns<double>& B, Columns<double>& X) {
    return run(Q, exit, &components, B, X, false);
  }
  SolveResult solve_transposed(const CsrView<double>& Q, const std::vector<double>& exit,
                               const SccResult& components, const Columns<double>& C, Columns<double>& Y) {
    return run(Q, exit, &components, C, Y, true);
  }

  // The same two solves of a system checked once by check_system (SolveSteps.hpp): only the
  // right-hand sides are checked, and each solve still has its residual verdict. Analyze's forward
  // and adjoint solves take this, each on its own solver so that they can run side by side.
  SolveResult solve(const CheckedSystem& system, const Columns<double>& B, Columns<double>& X) {
    return run(system.Q(), system.exit(), &system.components(), B, X, false, &system);
  }
  SolveResult solve_transposed(const CheckedSystem& system, const Columns<double>& C, Columns<double>& Y) {
    return run(system.Q(), system.exit(), &system.components(), C, Y, true, &system);
  }

  // Storage the caller no longer needs, which the backend may keep as scratch for later solves
  // instead of touching fresh pages (analyze hands on a forward right-hand side before the adjoint
  // solve). A hint only: the answers do not depend on it.
  virtual void lend_storage(std::vector<double>&& storage) { (void)storage; }

private:
  // What each backend implements: A X = B, or Aᵀ X = B when transposed; components is null when the
  // caller does not know them; checked is the CheckedSystem of Q when it was checked already (then
  // check_before_solve checks only B). A backend may keep workspaces between calls (not for
  // concurrent use).
  virtual SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                          const Columns<double>& B, Columns<double>& X, bool transposed,
                          const CheckedSystem* checked) = 0;
  SolveResult run(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult* components,
                  const Columns<double>& B, Columns<double>& X, bool transposed) {
    return run(Q, exit, components, B, X, transposed, nullptr);
  }

  // A matrix is viewed only once its arrays are known to fit (find_structure_problem).
  SolveResult checked(const CsrMatrix<double>& Q, const std::vector<double>& exit, const SccResult* components,
                      const Columns<double>& B, Columns<double>& X, bool transposed) {
    if (auto problem = find_structure_problem(Q)) {
      X.clear();
      return SolveResult{SolveStatus::InvalidInput, 0.0, 0, *problem};
    }
    return run(CsrView<double>(Q), exit, components, B, X, transposed);
  }
};

}  // namespace mrsc::solver
