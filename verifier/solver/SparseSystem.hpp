// The linear system of the exact analysis: A = I − Q over the transient states of an absorbing chain,
// as plain data (the "I − Q" step of the chain pipeline, docs/exact-analysis.md). Checks: SystemChecks.hpp.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <vector>

namespace mrsc::solver {

// A sparse n×n matrix in compressed sparse row form. Here it always holds the substochastic transient
// matrix Q: row i lists the transitions out of transient state i, entry (i, j) the probability of
// stepping from i to transient state j in one step. The entries of row i are
// col/val[row_begin[i] .. row_begin[i+1]); columns need not be sorted, repeated (i, j) entries add
// up, explicit zeros are allowed (they are not transitions). Scalar is double or mpq_class.
template <class Scalar>
struct CsrMatrix {
  int n = 0;
  std::vector<std::int64_t> row_begin;  // n + 1 offsets, row_begin[0] = 0, row_begin[n] = col.size()
  std::vector<int> col;
  std::vector<Scalar> val;

  std::int64_t nonzeros() const { return static_cast<std::int64_t>(col.size()); }
};

// The same matrix without owning it: the chain's own transitions, read in place rather than copied
// (a copy of a million-transition matrix costs more than finding its components).
// A view is well formed by contract: row_begin has n + 1 entries and col and val row_begin[n] each
// (the rest, order, range and values, is what find_input_problem checks). A CsrMatrix converts to one
// implicitly, so that a function taking a view takes either.
template <class Scalar>
struct CsrView {
  int n = 0;
  const std::int64_t* row_begin = nullptr;  // n + 1 offsets
  const int* col = nullptr;
  const Scalar* val = nullptr;

  CsrView() = default;
  CsrView(int n_, const std::int64_t* row_begin_, const int* col_, const Scalar* val_)
      : n(n_), row_begin(row_begin_), col(col_), val(val_) {}
  CsrView(const CsrMatrix<Scalar>& Q)  // NOLINT(google-explicit-constructor): a matrix is a view of itself
      : n(Q.n), row_begin(Q.row_begin.data()), col(Q.col.data()), val(Q.val.data()) {}

  std::int64_t nonzeros() const { return n > 0 ? row_begin[n] : 0; }
};

template <class Scalar>
CsrView<Scalar> view_of(const CsrMatrix<Scalar>& Q) {
  return CsrView<Scalar>(Q);
}

// Several dense vectors of length n: right-hand sides, or solutions (one vector per column).
template <class Scalar>
using Columns = std::vector<std::vector<Scalar>>;

// The system matrix A = I − Q of (Q, exit), where exit_i = 1 − Σ_j Q_ij is the probability of leaving
// the transient set from i in one step. The caller supplies exit accurately (it knows the absorbing
// transitions); the solvers never recompute it from Q.
//
//   A_ij = −Q_ij                         (i ≠ j)
//   A_ii = exit_i + Σ_{j≠i} Q_ij         (equal to 1 − Q_ii, but formed without cancellation)
//
// Why the diagonal is not 1 − Q_ii: a state that almost surely stays put has Q_ii = 1 − 1e-15, and
// 1 − Q_ii in doubles keeps at most one or two correct digits of 1e-15 (Q_ii itself is already
// rounded). exit_i + Σ_{j≠i} Q_ij adds non-negative numbers only, so every digit is kept. Q_ii never
// enters A at all. The same formula in rationals gives exactly 1 − Q_ii when the row sums are 1.
//
// With this diagonal A is a Z-matrix whose every row has diagonal surplus
// A_ii − Σ_{j≠i} |A_ij| = exit_i ≥ 0, which is what the singularity test of Components.hpp uses.
template <class Scalar>
Scalar system_diagonal(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit, int i) {
  Scalar d = exit[i];
  for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
    if (Q.col[e] != i) d += Q.val[e];
  return d;
}

template <class Scalar>
Scalar system_diagonal(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit, int i) {
  return system_diagonal(CsrView<Scalar>(Q), exit, i);
}

template <class Scalar>
std::vector<Scalar> system_diagonal(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit) {
  std::vector<Scalar> d(Q.n);
  for (int i = 0; i < Q.n; ++i) d[i] = system_diagonal(Q, exit, i);
  return d;
}

template <class Scalar>
std::vector<Scalar> system_diagonal(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit) {
  return system_diagonal(CsrView<Scalar>(Q), exit);
}

}  // namespace mrsc::solver
