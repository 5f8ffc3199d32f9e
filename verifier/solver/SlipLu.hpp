// Exact solution of one square rational block by SLIP_LU, SuiteSparse's integer-preserving sparse LU:
// the only file pair that sees SLIP_LU.h (and the GMP allocator dance it requires).
#pragma once

#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <gmpxx.h>

#include <string>

namespace mrsc::solver {

// Replaces every column b of rhs by the exact x with A x = b (transposed: Aᵀ x = b). A is square, in
// CSR form with sorted, unrepeated columns (SystemBlock.hpp). Returns Converged, Singular when SLIP_LU
// finds A singular, or NotConverged with a reason in why when SLIP_LU fails otherwise (out of memory,
// or SLIP_LU already initialised by other code in the process). Not for concurrent use with other GMP
// work in other threads: while SLIP_LU runs, GMP allocates through SLIP_LU's global bookkeeping.
SolveStatus slip_solve(const CsrMatrix<mpq_class>& A, Columns<mpq_class>& rhs, bool transposed, std::string& why);

}  // namespace mrsc::solver
