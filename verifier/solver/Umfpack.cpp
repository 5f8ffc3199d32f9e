// UMFPACK's symbolic and numeric factorization and solve, with handles freed on every path.
// See Umfpack.hpp. UMFPACK reads compressed columns; our CSR of A is exactly the CSC of Aᵀ.
#include "mrsc/verifier/solver/Umfpack.hpp"

#include <umfpack.h>

#include <algorithm>
#include <vector>

namespace mrsc::solver {

struct UmfpackLu::Factors {
  SuiteSparse_long n = 0;
  std::vector<SuiteSparse_long> pointers;  // CSC column pointers of M = Aᵀ (= CSR row pointers of A)
  std::vector<SuiteSparse_long> indices;   // CSC row indices of M (= CSR column indices of A)
  std::vector<double> values;
  double control[UMFPACK_CONTROL];
  void* symbolic = nullptr;
  void* numeric = nullptr;

  ~Factors() {
    if (numeric) umfpack_dl_free_numeric(&numeric);
    if (symbolic) umfpack_dl_free_symbolic(&symbolic);
  }
};

namespace {
std::string umfpack_failure(const char* step, SuiteSparse_long status) {
  return std::string("UMFPACK ") + step + " failed with status " + std::to_string(status) +
         (status == UMFPACK_ERROR_out_of_memory ? " (out of memory)" : "");
}
}  // namespace

UmfpackLu::UmfpackLu() : factors_(std::make_unique<Factors>()) {
  umfpack_dl_defaults(factors_->control);
}

UmfpackLu::UmfpackLu(const CsrMatrix<double>& A) : UmfpackLu() { factorize(A); }

void UmfpackLu::factorize(const CsrMatrix<double>& A) {
  Factors& f = *factors_;
  double info[UMFPACK_INFO];
  const bool same_pattern = f.symbolic && f.n == A.n && std::equal(A.row_begin.begin(), A.row_begin.end(),
                                                                    f.pointers.begin(), f.pointers.end()) &&
                            std::equal(A.col.begin(), A.col.end(), f.indices.begin(), f.indices.end());
  if (f.numeric) umfpack_dl_free_numeric(&f.numeric);
  reused_symbolic_ = same_pattern;
  if (!same_pattern) {
    if (f.symbolic) umfpack_dl_free_symbolic(&f.symbolic);
    f.n = A.n;
    f.pointers.assign(A.row_begin.begin(), A.row_begin.end());
    f.indices.assign(A.col.begin(), A.col.end());
  }
  f.values.assign(A.val.begin(), A.val.end());
  if (!same_pattern) {
    const SuiteSparse_long status = umfpack_dl_symbolic(f.n, f.n, f.pointers.data(), f.indices.data(),
                                                        f.values.data(), &f.symbolic, f.control, info);
    if (status != UMFPACK_OK) {
      f.symbolic = nullptr;
      status_ = SolveStatus::NotConverged;
      detail_ = umfpack_failure("symbolic analysis", status);
      return;
    }
  }
  const SuiteSparse_long status = umfpack_dl_numeric(f.pointers.data(), f.indices.data(), f.values.data(),
                                                     f.symbolic, &f.numeric, f.control, info);
  rcond_ = info[UMFPACK_RCOND];
  detail_.clear();
  if (status == UMFPACK_WARNING_singular_matrix) {
    status_ = SolveStatus::Singular;
    detail_ = "UMFPACK found the matrix singular (a zero pivot)";
  } else if (status != UMFPACK_OK) {
    status_ = SolveStatus::NotConverged;
    detail_ = umfpack_failure("numeric factorization", status);
  } else {
    status_ = SolveStatus::Converged;
  }
}

UmfpackLu::~UmfpackLu() = default;

SolveStatus UmfpackLu::solve(const double* b, double* x, bool transposed) const {
  if (status_ != SolveStatus::Converged) return status_;
  const Factors& f = *factors_;
  double info[UMFPACK_INFO];
  // UMFPACK holds M = Aᵀ: A x = b is Mᵀ x = b (UMFPACK_At), Aᵀ x = b is M x = b (UMFPACK_A).
  const SuiteSparse_long sys = transposed ? UMFPACK_A : UMFPACK_At;
  const SuiteSparse_long status = umfpack_dl_solve(sys, f.pointers.data(), f.indices.data(), f.values.data(), x,
                                                   b, f.numeric, f.control, info);
  if (status == UMFPACK_WARNING_singular_matrix) return SolveStatus::Singular;
  return status == UMFPACK_OK ? SolveStatus::Converged : SolveStatus::NotConverged;
}

}  // namespace mrsc::solver
