// SLIP_backslash on one block, with SLIP_LU's global state confined to a scoped session.
// See SlipLu.hpp. SLIP_LU reads compressed columns of integers; it scales our rationals itself.
#include "mrsc/verifier/solver/SlipLu.hpp"

// SLIP_LU.h has no extern "C" guard of its own; gmp.h and mpfr.h must come first, with C++ linkage.
#include <gmp.h>
#include <mpfr.h>
extern "C" {
#include <SLIP_LU.h>
}

#include <memory>
#include <mutex>
#include <numeric>
#include <vector>

namespace mrsc::solver {

namespace {

std::mutex& slip_mutex() {
  static std::mutex mutex;
  return mutex;
}

// SLIP_initialize installs SLIP_LU's own allocators into GMP for the whole process
// (mp_set_memory_functions). They record allocations in a global list that only SLIP_LU's wrappers
// reset, so every mpq_class operation elsewhere would pay a linear search per free, and SLIP_finalize
// does not put GMP's previous allocators back. This session saves them, initialises, and on leaving
// finalises and restores them: mpq_class code outside the session never runs on SLIP_LU's allocators.
// The lock makes repeated and nested use from several threads safe for SLIP_LU's own globals.
class SlipSession {
public:
  SlipSession() : lock_(slip_mutex()) {
    mp_get_memory_functions(&allocate_, &reallocate_, &free_);
    status_ = SLIP_initialize();
  }
  ~SlipSession() {
    if (status_ == SLIP_OK) SLIP_finalize();
    mp_set_memory_functions(allocate_, reallocate_, free_);
  }
  SlipSession(const SlipSession&) = delete;
  SlipSession& operator=(const SlipSession&) = delete;

  SLIP_info status() const { return status_; }

private:
  std::lock_guard<std::mutex> lock_;
  void* (*allocate_)(size_t) = nullptr;
  void* (*reallocate_)(void*, size_t, size_t) = nullptr;
  void (*free_)(void*, size_t) = nullptr;
  SLIP_info status_ = SLIP_PANIC;
};

// SLIP_matrix_free needs an initialised SLIP_LU: every Matrix must die inside its session.
struct MatrixFree {
  void operator()(SLIP_matrix* m) const { SLIP_matrix_free(&m, nullptr); }
};
using Matrix = std::unique_ptr<SLIP_matrix, MatrixFree>;

std::string slip_failure(const char* step, SLIP_info info) {
  const char* what = info == SLIP_OUT_OF_MEMORY     ? "out of memory"
                     : info == SLIP_INCORRECT_INPUT ? "incorrect input"
                     : info == SLIP_INCORRECT       ? "incorrect solution"
                     : info == SLIP_PANIC           ? "used without initialisation"
                                                    : "error";
  return std::string("SLIP_LU ") + step + " failed (" + what + ", status " + std::to_string(info) + ")";
}

}  // namespace

SolveStatus slip_solve(const CsrMatrix<mpq_class>& A, Columns<mpq_class>& rhs, bool transposed, std::string& why) {
  const std::int64_t n = A.n;
  const std::int64_t nnz = A.nonzeros();
  const std::int64_t columns = static_cast<std::int64_t>(rhs.size());
  if (n == 0 || columns == 0) return SolveStatus::Converged;

  // Compressed columns of the matrix SLIP_LU factors. Our CSR of A is the CSC of Aᵀ, which is what
  // the transposed solve needs; for A itself, transpose the pattern (source[k]: entry of A.val).
  std::vector<std::int64_t> pointers(n + 1, 0), indices(nnz), source(nnz);
  if (transposed) {
    pointers.assign(A.row_begin.begin(), A.row_begin.end());
    indices.assign(A.col.begin(), A.col.end());
    std::iota(source.begin(), source.end(), std::int64_t{0});
  } else {
    for (int j : A.col) ++pointers[j + 1];
    std::partial_sum(pointers.begin(), pointers.end(), pointers.begin());
    std::vector<std::int64_t> next(pointers.begin(), pointers.end() - 1);
    for (int i = 0; i < A.n; ++i)
      for (std::int64_t e = A.row_begin[i]; e < A.row_begin[i + 1]; ++e) {
        const std::int64_t k = next[A.col[e]]++;
        indices[k] = i;
        source[k] = e;
      }
  }

  const SlipSession session;  // declared first, so it ends after every Matrix below
  if (session.status() != SLIP_OK) {
    why = "SLIP_LU could not be initialised (is it initialised elsewhere in this process?)";
    return SolveStatus::NotConverged;
  }
  SLIP_info info = SLIP_OK;
  auto failed = [&](const char* step) {
    why = slip_failure(step, info);
    return SolveStatus::NotConverged;
  };

  SLIP_matrix* raw = nullptr;
  info = SLIP_matrix_allocate(&raw, SLIP_CSC, SLIP_MPQ, n, n, nnz, false, true, nullptr);
  Matrix rational_matrix(raw);
  if (info != SLIP_OK) return failed("allocating the matrix");
  for (std::int64_t c = 0; c <= n; ++c) rational_matrix->p[c] = pointers[c];
  for (std::int64_t k = 0; k < nnz; ++k) {
    rational_matrix->i[k] = indices[k];
    if ((info = SLIP_mpq_set(rational_matrix->x.mpq[k], A.val[source[k]].get_mpq_t())) != SLIP_OK)
      return failed("copying the matrix");
  }
  raw = nullptr;
  info = SLIP_matrix_copy(&raw, SLIP_CSC, SLIP_MPZ, rational_matrix.get(), nullptr);
  const Matrix integer_matrix(raw);
  if (info != SLIP_OK) return failed("scaling the matrix to integers");
  rational_matrix.reset();

  raw = nullptr;
  info = SLIP_matrix_allocate(&raw, SLIP_DENSE, SLIP_MPQ, n, columns, n * columns, false, true, nullptr);
  Matrix rational_rhs(raw);
  if (info != SLIP_OK) return failed("allocating the right-hand sides");
  for (std::int64_t r = 0; r < columns; ++r)
    for (std::int64_t i = 0; i < n; ++i)
      if ((info = SLIP_mpq_set(SLIP_2D(rational_rhs, i, r, mpq), rhs[r][i].get_mpq_t())) != SLIP_OK)
        return failed("copying the right-hand sides");
  raw = nullptr;
  info = SLIP_matrix_copy(&raw, SLIP_DENSE, SLIP_MPZ, rational_rhs.get(), nullptr);
  const Matrix integer_rhs(raw);
  if (info != SLIP_OK) return failed("scaling the right-hand sides to integers");
  rational_rhs.reset();

  raw = nullptr;
  info = SLIP_backslash(&raw, SLIP_MPQ, integer_matrix.get(), integer_rhs.get(), nullptr);
  const Matrix solution(raw);
  if (info == SLIP_SINGULAR) {
    why = "SLIP_LU found a component of " + std::to_string(n) + " states singular";
    return SolveStatus::Singular;
  }
  if (info != SLIP_OK) return failed("solving");
  for (std::int64_t r = 0; r < columns; ++r)
    for (std::int64_t i = 0; i < n; ++i)
      if ((info = SLIP_mpq_set(rhs[r][i].get_mpq_t(), SLIP_2D(solution, i, r, mpq))) != SLIP_OK)
        return failed("copying the solution");
  return SolveStatus::Converged;
}

}  // namespace mrsc::solver
