// Printers for the solve status (the CLI and the test messages show these names).
// See SolveResult.hpp.
#include "mrsc/verifier/solver/SolveResult.hpp"

#include <ostream>

namespace mrsc::solver {

std::string_view to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::NotConverged: return "not converged";
    case SolveStatus::Singular: return "singular";
    case SolveStatus::ResidualTooLarge: return "residual too large";
    case SolveStatus::InvalidInput: return "invalid input";
  }
  return "unknown status";
}

std::ostream& operator<<(std::ostream& out, SolveStatus status) { return out << to_string(status); }

}  // namespace mrsc::solver
