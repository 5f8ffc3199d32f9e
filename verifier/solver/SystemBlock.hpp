// One diagonal block A_CC of A = I − Q (a component, or all states) as a sorted, merged CSR matrix: the
// form UMFPACK, SLIP_LU and Eigen take. The diagonal follows SparseSystem.hpp.
#pragma once

#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <span>
#include <vector>

namespace mrsc::solver {

// A restricted to the rows and columns of `states`, renumbered 0 .. m−1 in the given order. The result
// holds A itself (not Q): off-diagonal entries −Q_ij with columns sorted, repeated entries added and
// zeros dropped, and always the diagonal A_ii = exit_i + Σ_{j≠i} Q_ij, summed over *all* j (also
// those outside `states`). `local` is scratch of size Q.n holding −1 everywhere; it is restored.
template <class Scalar>
CsrMatrix<Scalar> system_block(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit,
                               std::span<const int> states, std::vector<int>& local);
template <class Scalar>
CsrMatrix<Scalar> system_block(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit,
                               std::span<const int> states, std::vector<int>& local) {
  return system_block(CsrView<Scalar>(Q), exit, states, local);
}

}  // namespace mrsc::solver
