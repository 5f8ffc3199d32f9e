// One sparse LU factorization by UMFPACK (SuiteSparse) behind RAII handles: the only file pair that
// sees umfpack.h. Used by the lu backend (all of A) and the topological one (each larger component).
#pragma once

#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <memory>
#include <string>

namespace mrsc::solver {

class UmfpackLu {
public:
  // Factorizes the square matrix A, given in CSR form with sorted, unrepeated columns (SystemBlock.hpp
  // gives that form). status() is Converged when the factors are ready, Singular when UMFPACK finds
  // a zero pivot, NotConverged when UMFPACK fails otherwise (out of memory, ...).
  explicit UmfpackLu(const CsrMatrix<double>& A);
  // No factors yet (status NotConverged) until factorize().
  UmfpackLu();
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // Factorizes A in place of the factors held. When A has the nonzero pattern of the matrix factorized
  // before (same n, row offsets and columns), UMFPACK's symbolic analysis (its column ordering and
  // the structure of the factors) is kept and only the numeric factorization is redone, as UMFPACK's
  // user guide recommends for a sequence of matrices of one pattern (the clustered components of a
  // chain repeat their structure): the ordering chosen for the first matrix of the pattern serves all.
  void factorize(const CsrMatrix<double>& A);
  bool reused_symbolic() const { return reused_symbolic_; }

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
  bool reused_symbolic_ = false;
};

}  // namespace mrsc::solver
