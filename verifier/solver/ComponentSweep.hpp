// The double topological solve: one sweep over the strongly connected components, each solved as it
// comes, by the cheapest exact method for its size, with every scratch kept between solves.
#pragma once

#include "mrsc/model/StopCondition.hpp"
#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/DenseBlock.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"
#include "mrsc/verifier/solver/Umfpack.hpp"

#include <string>
#include <vector>

namespace mrsc::solver {

// What a sweep needs besides its input, kept by the solver between solves: page faults on fresh
// scratch cost more here than the arithmetic (about 16 µs per 4 KiB page on the development machine).
struct SweepWorkspace {
  std::vector<int> local;    // state → its index inside the component being solved, −1 elsewhere
  std::vector<double> sums;  // one accumulator per right-hand side
  std::vector<double> own;   // and one for the residual's sums
  DenseBlock dense;          // components of 2 .. kDenseLimit states
  UmfpackLu sparse;          // larger ones; keeps its symbolic analysis while their pattern repeats
  Columns<double> block_rhs; // the larger component's right-hand sides
  std::vector<double> block_x;
};

// How many components each method solved, for the result's detail line.
struct SweepCounts {
  long single = 0, dense = 0, sparse = 0, sparse_reused = 0;
  int largest = 0;
};

// Solves A X = B (transposed: Aᵀ X = B), A = I − Q, given Q's components in a successors-first
// numbering (Components.hpp), in the scheme of TopologicalSweep.hpp (the same equations, the same
// order of components): a single state in closed form, x_i = (b_i + Σ_{j≠i} Q_ij x_j) / A_ii, read in
// one pass over its row for every column at once; a component of up to kDenseLimit states by dense LU
// (DenseBlock.hpp); a larger one by UMFPACK (Umfpack.hpp), whose symbolic analysis is reused while
// consecutive large components have one pattern. Returns Converged, or the failure with why.
//
// With residual not null and not transposed, the sweep also measures ‖A X − B‖∞ into *residual: each
// row as soon as its component is solved, when every value of X it reads is final (successors
// first), by residual_inf's arithmetic (SystemChecks.hpp), so *residual is bit for bit the value
// residual_inf gives of the final X (+infinity when a value is not finite), without another pass over
// Q. Meaningful only when the sweep returns Converged. Transposed, nothing is measured here (the
// adjoint's residual sums each row over all of Q in index order: residual_inf after the sweep).
//
// diagonal, when not null, is A's diagonal as system_diagonal gives it (a CheckedSystem's): the
// transposed sweep then divides by it instead of summing each single state's row first, with the
// same bits.
SolveStatus component_sweep(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& scc,
                            const Columns<double>& B, Columns<double>& X, bool transposed, SweepWorkspace& ws,
                            SweepCounts& counts, std::string& why, const StopCondition* stop,
                            double* residual = nullptr, const double* diagonal = nullptr);

// "7 components: 5 single states in closed form, 1 by dense LU, 1 (the largest 80 states) by UMFPACK".
std::string describe_sweep(const SweepCounts& counts);

}  // namespace mrsc::solver
