// make_solver: one switch over SolverKind. See SolverFactory.hpp.
// Adding a backend means one file pair and one case here.
#include "mrsc/verifier/solver/SolverFactory.hpp"

#include "mrsc/verifier/solver/IterativeSolver.hpp"
#include "mrsc/verifier/solver/LuSolver.hpp"
#include "mrsc/verifier/solver/RationalDoubleSolver.hpp"
#include "mrsc/verifier/solver/TopologicalSolver.hpp"

#include <stdexcept>

namespace mrsc::solver {

std::unique_ptr<LinearSolver> make_solver(const SolverOptions& options) {
  switch (options.kind) {
    case SolverKind::Topological: return std::make_unique<TopologicalSolver>(options);
    case SolverKind::Lu: return std::make_unique<LuSolver>(options);
    case SolverKind::Iterative: return std::make_unique<IterativeSolver>(options);
    case SolverKind::Rational: return std::make_unique<RationalDoubleSolver>(options);
  }
  throw std::logic_error("make_solver: unknown SolverKind");
}

}  // namespace mrsc::solver
