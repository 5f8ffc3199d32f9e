// The block back-substitution over strongly connected components of the rational solver: single states
// in closed form, larger components by a given block solver (the double one is ComponentSweep.hpp).
#pragma once

#include "mrsc/model/StopCondition.hpp"
#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolveResult.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"
#include "mrsc/verifier/solver/SystemBlock.hpp"

#include <string>
#include <vector>

namespace mrsc::solver {

// Solves A X = B (transposed: Aᵀ X = B) for A = I − Q, given the components of Q (Components.hpp).
//
// A X = B: row i reads A_ii x_i − Σ_{j≠i} Q_ij x_j = b_i, so x_i needs its successors. Components
// are taken successors first (0, 1, 2, ...); a single state is x_i = (b_i + Σ_{j≠i} Q_ij x_j) / A_ii,
// a larger component C solves A_CC x_C = b_C + Σ_{j∉C} Q_Cj x_j with the block solver.
// Aᵀ X = B: column j reads A_jj x_j − Σ_{i≠j} Q_ij x_i = b_j, so x_j needs its predecessors.
// Components are taken predecessors first (count−1 down to 0), and each solved component pushes
// Q_ij x_i into the right-hand sides of its successors j.
//
// block_solve(const CsrMatrix<Scalar>& A_CC, Columns<Scalar>& rhs, bool transposed, std::string& why)
// replaces rhs by the solution and returns Converged, or a failure status with a reason in why. Every
// state's system row is visited a constant number of times: O(nnz · columns) plus the block solves.
template <class Scalar, class BlockSolver>
SolveStatus topological_sweep(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc,
                              const Columns<Scalar>& B, Columns<Scalar>& X, bool transposed,
                              BlockSolver&& block_solve, std::string& why, const StopCondition* stop = nullptr) {
  const std::size_t columns = B.size();
  std::vector<int> local(Q.n, -1);
  Columns<Scalar> rhs(columns);

  if (!transposed) X.assign(columns, std::vector<Scalar>(Q.n, Scalar(0)));
  else X = B;  // X holds the accumulated right-hand sides until each state is solved

  for (int step = 0; step < scc.count; ++step) {
    if ((step & 255) == 0) poll(stop, "solving the chain");
    const int c = transposed ? scc.count - 1 - step : step;
    const auto members = scc.members(c);

    if (members.size() == 1) {
      const int i = members[0];
      const Scalar d = system_diagonal(Q, exit, i);
      if (d == 0) {
        why = "the diagonal of transient state " + std::to_string(i) + " is 0 (it never leaves)";
        return SolveStatus::Singular;
      }
      for (std::size_t r = 0; r < columns; ++r) {
        if (!transposed) {
          Scalar s = B[r][i];
          for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
            if (Q.col[e] != i) s += Q.val[e] * X[r][Q.col[e]];
          X[r][i] = s / d;
        } else {
          X[r][i] /= d;
        }
      }
    } else {
      const CsrMatrix<Scalar> A = system_block(Q, exit, members, local);
      for (std::size_t r = 0; r < columns; ++r) {
        rhs[r].resize(members.size());
        for (std::size_t li = 0; li < members.size(); ++li) {
          const int i = members[li];
          if (!transposed) {
            Scalar s = B[r][i];
            for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
              if (scc.component[Q.col[e]] != c) s += Q.val[e] * X[r][Q.col[e]];
            rhs[r][li] = s;
          } else {
            rhs[r][li] = X[r][i];
          }
        }
      }
      const SolveStatus status = block_solve(A, rhs, transposed, why);
      if (status != SolveStatus::Converged) return status;
      for (std::size_t r = 0; r < columns; ++r)
        for (std::size_t li = 0; li < members.size(); ++li) X[r][members[li]] = rhs[r][li];
    }

    if (transposed)  // push the solved values into the successors' right-hand sides
      for (const int i : members)
        for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
          const int j = Q.col[e];
          if (scc.component[j] != c)
            for (std::size_t r = 0; r < columns; ++r) X[r][j] += Q.val[e] * X[r][i];
        }
  }
  return SolveStatus::Converged;
}

// "7 components: 5 single states in closed form, 2 larger (the largest 12 states) by UMFPACK".
inline std::string describe_sweep(const SccResult& scc, const std::string& block_solver_name) {
  int singles = 0;
  for (int c = 0; c < scc.count; ++c) singles += scc.size(c) == 1 ? 1 : 0;
  std::string text = std::to_string(scc.count) + (scc.count == 1 ? " component: " : " components: ") +
                     std::to_string(singles) + " single states in closed form";
  if (singles < scc.count)
    text += ", " + std::to_string(scc.count - singles) + " larger (the largest " +
            std::to_string(scc.largest()) + " states) by " + block_solver_name;
  return text;
}

}  // namespace mrsc::solver
