// The one place that chooses a linear-solver backend from the options.
// Storm's solver factory, without fallbacks: the kind asked for is the kind used.
#pragma once

#include "mrsc/verifier/solver/LinearSolver.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <memory>

namespace mrsc::solver {

// The backend options.kind names, holding a copy of options. For rational input use RationalSolver
// (RationalSolver.hpp) directly; kind = rational here solves double input exactly.
std::unique_ptr<LinearSolver> make_solver(const SolverOptions& options);

}  // namespace mrsc::solver
