// Gauss-Seidel on A x = b with A_ii = exit_i + Σ_{j≠i} Q_ij and A_ij = −Q_ij (see SparseSystem.hpp):
// x_i ← (b_i + Σ_{j≠i} Q_ij x_j) / A_ii, sweeping i = 0..n−1; the transpose uses Q's columns.
#include "mrsc/verifier/solver/IterativeSolver.hpp"

#include "mrsc/verifier/solver/SolveSteps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrsc::solver {

namespace {

// Q or Qᵀ in CSR, without diagonal entries (the diagonal of A is formed separately).
CsrMatrix<double> off_diagonal(const CsrView<double>& Q, bool transposed) {
  CsrMatrix<double> M;
  M.n = Q.n;
  M.row_begin.assign(static_cast<std::size_t>(Q.n) + 1, 0);
  for (int i = 0; i < Q.n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.col[e] != i) ++M.row_begin[static_cast<std::size_t>(transposed ? Q.col[e] : i) + 1];
  for (int i = 0; i < Q.n; ++i) M.row_begin[static_cast<std::size_t>(i) + 1] += M.row_begin[static_cast<std::size_t>(i)];
  M.col.resize(static_cast<std::size_t>(M.row_begin.back()));
  M.val.resize(M.col.size());
  std::vector<std::int64_t> fill(M.row_begin.begin(), M.row_begin.end() - 1);
  for (int i = 0; i < Q.n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      int j = Q.col[e];
      if (j == i) continue;
      int row = transposed ? j : i, col = transposed ? i : j;
      auto k = static_cast<std::size_t>(fill[static_cast<std::size_t>(row)]++);
      M.col[k] = col;
      M.val[k] = Q.val[e];
    }
  return M;
}

}  // namespace

SolveResult IterativeSolver::run(const CsrView<double>& Q, const std::vector<double>& exit,
                                 const SccResult* components, const Columns<double>& B, Columns<double>& X,
                                 bool transposed, const CheckedSystem* checked) {
  if (!(options_.tolerance >= 0) || !std::isfinite(options_.tolerance) || options_.max_iterations < 0) {
    X.clear();
    return SolveResult{SolveStatus::InvalidInput, 0.0, 0,
                       "the iterative solver needs a tolerance >= 0 and an iteration limit >= 0"};
  }
  SolveComponents found;
  if (auto refused = check_before_solve(Q, exit, B, options_, components, checked, found, X)) return *refused;
  X.assign(B.size(), std::vector<double>(static_cast<std::size_t>(Q.n), 0.0));
  if (Q.n == 0) return finish_solve(SolveStatus::Converged, "empty system", 0, Q, exit, B, X, transposed, options_);

  const std::vector<double> diag = system_diagonal(Q, exit);
  const CsrMatrix<double> M = off_diagonal(Q, transposed);
  long sweeps = 0;
  double worst = 0.0;
  bool converged = true;
  for (std::size_t r = 0; r < B.size(); ++r) {
    const std::vector<double>& b = B[r];
    std::vector<double>& x = X[r];
    double scale = 1.0;
    for (double v : b) scale = std::max(scale, std::fabs(v));
    const double target = options_.tolerance * scale;
    double residual = 0.0;
    long k = 0;
    for (;; ++k) {
      // The residual of the current x, measured exactly as the verdict will be (before a sweep).
      residual = 0.0;
      for (int i = 0; i < M.n; ++i) {
        double s = b[static_cast<std::size_t>(i)];
        for (std::int64_t e = M.row_begin[i]; e < M.row_begin[i + 1]; ++e) s += M.val[static_cast<std::size_t>(e)] * x[static_cast<std::size_t>(M.col[static_cast<std::size_t>(e)])];
        residual = std::max(residual, std::fabs(diag[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)] - s));
      }
      if (residual <= target || k >= options_.max_iterations) break;
      poll(options_.stop, "solving the chain (Gauss-Seidel)");
      for (int i = 0; i < M.n; ++i) {
        double s = b[static_cast<std::size_t>(i)];
        for (std::int64_t e = M.row_begin[i]; e < M.row_begin[i + 1]; ++e) s += M.val[static_cast<std::size_t>(e)] * x[static_cast<std::size_t>(M.col[static_cast<std::size_t>(e)])];
        x[static_cast<std::size_t>(i)] = s / diag[static_cast<std::size_t>(i)];
      }
    }
    sweeps = std::max(sweeps, k);
    worst = std::max(worst, residual / scale);
    if (!(residual <= target)) converged = false;
  }
  char detail[200];
  std::snprintf(detail, sizeof detail, "Gauss-Seidel %s after %ld sweep%s: relative residual %.3g, tolerance %.3g%s",
                converged ? "converged" : "stopped", sweeps, sweeps == 1 ? "" : "s", worst, options_.tolerance,
                converged ? "" : " not reached");
  return finish_solve(converged ? SolveStatus::Converged : SolveStatus::NotConverged, detail, sweeps, Q, exit, B, X,
                      transposed, options_);
}

}  // namespace mrsc::solver
