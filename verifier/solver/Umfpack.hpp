// One sparse LU factorization by UMFPACK (SuiteSparse) behind RAII handles: the only file pair that
// sees umfpack.h. Used by the lu backend (all of A) and the topological one (each larger component).
#pragma once

#include "verifier/solver/SolveResult.hpp"
#include "verifier/solver/SparseSystem.hpp"

#include <memory>
#include <string>

namespace mrsc::solver {

class UmfpackLu {
public:
  // Factorizes the square matrix A, given in CSR form with sorted, unrepeated columns (SystemBlock.hpp
  // gives that form). status() is Converged when the factors are ready, Singular when UMFPACK finds
  // a zero pivot, NotConverged when UMFPACK fails otherwise (out of memory, ...).
  explicit UmfpackLu(const CsrMatrix<double>& A);
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  SolveStatus status() const { return status_; }
  const std::string& detail() const { return detail_; }
  double rcond() const { return rcond_; }  // UMFPACK's estimate of the reciprocal condition number

  // x = A⁻¹ b (transposed: x = A⁻ᵀ b), both of length n, with UMFPACK's iterative refinement.
  // Requires status() == Converged; returns Singular or NotConverged when UMFPACK reports a failure.
  SolveStatus solve(const double* b, double* x, bool transposed) const;

private:
  struct Factors;
  std::unique_ptr<Factors> factors_;
  SolveStatus status_ = SolveStatus::NotConverged;
  std::string detail_;
  double rcond_ = 0.0;
};

}  // namespace mrsc::solver
