// Doubles in, exact rationals inside, correctly rounded doubles out. See RationalDoubleSolver.hpp.
// Every finite double is a rational, so the conversion in is exact.
#include "mrsc/verifier/solver/RationalDoubleSolver.hpp"

#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolveSteps.hpp"

#include <cmath>
#include <limits>

namespace mrsc::solver {

namespace {
std::vector<mpq_class> exact(const std::vector<double>& values) {
  return std::vector<mpq_class>(values.begin(), values.end());
}

// The double nearest to q (mpq_class::get_d truncates towards zero).
double nearest(const mpq_class& q) {
  const double toward_zero = q.get_d();
  if (!std::isfinite(toward_zero)) return toward_zero;
  const double away = std::nextafter(toward_zero, sgn(q) >= 0 ? std::numeric_limits<double>::infinity()
                                                              : -std::numeric_limits<double>::infinity());
  if (!std::isfinite(away)) return toward_zero;
  return abs(q - mpq_class(away)) < abs(q - mpq_class(toward_zero)) ? away : toward_zero;
}
}  // namespace

SolveResult RationalDoubleSolver::run(const CsrView<double>& Q, const std::vector<double>& exit,
                                      const SccResult* components, const Columns<double>& B, Columns<double>& X,
                                      bool transposed, const CheckedSystem* checked) {
  SolveComponents found;  // the double checks first: NaN and infinity have no rational value
  if (auto refused = check_before_solve(Q, exit, B, options_, components, checked, found, X)) return *refused;

  const auto nnz = static_cast<std::size_t>(Q.nonzeros());
  CsrMatrix<mpq_class> exact_Q{Q.n, std::vector<std::int64_t>(Q.row_begin, Q.row_begin + (Q.n > 0 ? Q.n + 1 : 0)),
                               std::vector<int>(Q.col, Q.col + nnz), std::vector<mpq_class>(Q.val, Q.val + nnz)};
  Columns<mpq_class> exact_B, exact_X;
  for (const auto& b : B) exact_B.push_back(exact(b));
  const RationalSolver rational(options_);
  // The components found or checked above are the exact matrix's too: a double is 0 exactly when its
  // rational is.
  const SccResult& scc = *found.used;
  const SolveResult inner = transposed ? rational.solve_transposed(exact_Q, exact(exit), scc, exact_B, exact_X)
                                       : rational.solve(exact_Q, exact(exit), scc, exact_B, exact_X);
  X.assign(exact_X.size(), {});
  for (std::size_t r = 0; r < exact_X.size(); ++r)
    for (const mpq_class& v : exact_X[r]) X[r].push_back(nearest(v));
  if (inner.status != SolveStatus::Converged)
    return finish_solve(inner.status, inner.detail, 0, Q, exit, B, X, transposed, options_);
  SolveResult result = finish_solve(SolveStatus::Converged, inner.detail + ", then rounded to nearest double", 0, Q,
                                    exit, B, X, transposed, options_);
  result.exact = true;
  return result;
}

}  // namespace mrsc::solver
