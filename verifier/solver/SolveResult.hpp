// What a linear solve reports: a status value, the residual it verified, and a sentence for people.
// Every solver returns one; none returns an answer without saying how good it is.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

namespace mrsc::solver {

enum class SolveStatus {
  Converged,         // solved, and the residual is within the limit (exactly 0 for the rational solver)
  NotConverged,      // the method stopped without an answer (iteration limit, a failing library call)
  Singular,          // A is singular: some set of states never leaves (a closed class)
  ResidualTooLarge,  // an answer was computed but ‖A x − b‖∞ exceeds SolverOptions::residual_limit
  InvalidInput,      // sizes, indices, signs or row sums of the input are wrong; detail says which
};

std::string_view to_string(SolveStatus status);
std::ostream& operator<<(std::ostream& out, SolveStatus status);

struct SolveResult {
  SolveStatus status = SolveStatus::InvalidInput;
  double residual = 0.0;  // ‖A x − b‖∞, the largest over all columns (of Aᵀ y − c for a transposed solve)
  long iterations = 0;    // iterations of an iterative method; 0 for the direct ones
  std::string detail;     // what was done or what went wrong, in one line
  bool exact = false;     // true when A x − b was verified to be exactly 0 in rational arithmetic

  bool ok() const { return status == SolveStatus::Converged; }
};

}  // namespace mrsc::solver
