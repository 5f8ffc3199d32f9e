// The plain options of the linear-solver layer: which backend, and its limits. The CLI fills one
// (--solver NAME ...) and passes it down; nothing in the solvers reads global settings.
#pragma once

#include "mrsc/model/StopCondition.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace mrsc::solver {

enum class SolverKind {
  Topological,  // strongly connected components, successors first; singletons in closed form (default)
  Lu,           // one sparse LU (UMFPACK) of the whole of I − Q
  Iterative,    // Gauss-Seidel sweeps to a residual tolerance
  Rational,     // exact rational arithmetic (GMP), SLIP_LU for the larger components
};

// The command-line names: "topological", "lu", "iterative", "rational".
std::string_view to_string(SolverKind kind);
std::optional<SolverKind> try_parse_solver_kind(std::string_view name);
// As try_parse_solver_kind, but throws mrsc::InputError naming the accepted values.
SolverKind parse_solver_kind(std::string_view name);
// "topological, lu, iterative, rational" (for help texts and error messages).
std::string solver_kind_names();

struct SolverOptions {
  SolverKind kind = SolverKind::Topological;
  // Iterative only: stop when ‖A x − b‖∞ ≤ tolerance · max(1, ‖b‖∞) ...
  double tolerance = 1e-12;
  // ... or report NotConverged after this many sweeps (per right-hand side).
  long max_iterations = 10000;
  // Every double solve: ‖A x − b‖∞ above this (absolute) limit is ResidualTooLarge, never an answer.
  double residual_limit = 1e-9;
  // Input check of every solve: |Σ_j Q_ij + exit_i − 1| must not exceed this (0 = exactly 1, which
  // the rational solver can check exactly).
  double row_sum_tolerance = 1e-9;
  // --time-limit and SIGINT/SIGTERM, polled between components and sweeps (StoppedError).
  const StopCondition* stop = nullptr;
  // Threads for independent solves of one system: analyze's forward and adjoint solves run side by
  // side when this is above 1, and when it is 0 (as many as the machine has) on systems of 2 million
  // transitions or more. The answers do not depend on it.
  int threads = 0;
};

}  // namespace mrsc::solver
