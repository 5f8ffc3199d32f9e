// Random substochastic systems for the solver tests and a dense reference solution of them.
// Shapes: chains of tiny components (task DAGs) and chains of large ones (random cycles).
#pragma once

#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <cstdint>
#include <vector>

namespace mrsc::solver::testing {

struct TestSystem {
  CsrMatrix<double> Q;
  std::vector<double> exit;
};

// n states in consecutive blocks of `block` states. block == 1: a DAG with self-loops (every
// component a single state). block > 1: each block is strongly connected (a ring plus random chords,
// back edges included). Every state also has a few edges to later blocks and usually some exit mass,
// so no block is closed. Rows sum to 1 with exit up to rounding.
TestSystem random_system(int n, int block, std::uint64_t seed);

// Consecutive blocks of the given sizes, each strongly connected as above (a size-1 block is a single
// state, with or without a self-loop), with edges to later blocks only; the pattern of a block is
// drawn from `pattern_seed` and its weights from `seed`, so with the same pattern_seed blocks of one
// size repeat their structure (for UMFPACK's reused symbolic analysis) while their values differ.
// Some entries are repeated (i, j) pairs, which must add up.
TestSystem random_blocks(const std::vector<int>& sizes, std::uint64_t seed, std::uint64_t pattern_seed);

// Three right-hand sides: all ones (expected steps), random in [0, 1), and the unit vector e_0.
Columns<double> test_columns(int n, std::uint64_t seed);

// The solution of (I − Q) X = B (transposed: (I − Q)ᵀ X = B) by Eigen's dense partial-pivoting LU of
// the naively formed I − Q: an independent reference for well-conditioned systems.
Columns<double> dense_reference(const TestSystem& system, const Columns<double>& B, bool transposed);

// max over all entries of |a − b| / max(1, |b|); +infinity for different shapes.
double relative_difference(const Columns<double>& a, const Columns<double>& b);

}  // namespace mrsc::solver::testing
