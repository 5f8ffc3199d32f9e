// The component sweep of the double topological solver: closed form, dense LU or UMFPACK per component,
// successors first (predecessors first for the adjoint). See ComponentSweep.hpp.
#include "mrsc/verifier/solver/ComponentSweep.hpp"

#include "mrsc/verifier/solver/SystemBlock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace mrsc::solver {

namespace {

// Pointers to the columns, so that the inner loops index plain arrays; and the forward residual
// measured so far (measure: the forward sweep measures each row as soon as its component is solved).
struct ColumnPointers {
  std::vector<const double*> b;
  std::vector<double*> x;
  bool measure = false;
  double worst = 0.0;  // max |r_i| over the rows measured, +infinity once one is not finite
  const double* diagonal = nullptr;  // A_ii known (system_diagonal's), or null: summed from the row
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Takes r_i = (A_ii x_i - b_i) - sum_{j != i} Q_ij x_j of one column into the residual, as
// residual_inf does (SystemChecks.cpp): the same expression, so the same value; and a value of x_i
// that is not finite makes the residual infinite, as residual_inf's look at X does.
inline void take_row_residual(ColumnPointers& p, double d, double xi, double bi, double sum) {
  const double r = (d * xi - bi) - sum;
  if (!std::isfinite(r) || !std::isfinite(xi)) p.worst = kInfinity;
  else p.worst = std::max(p.worst, std::fabs(r));
}

// The residual of the rows of a solved component of several states (all of X they read is final):
// residual_inf's row, read again (the rows are in cache from the solve).
void measure_rows(const CsrView<double>& Q, const std::vector<double>& exit, std::span<const int> members,
                  ColumnPointers& p, std::size_t columns, std::vector<double>& sums) {
  for (const int i : members) {
    double d = exit[i];
    for (std::size_t r = 0; r < columns; ++r) sums[r] = 0.0;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      const int j = Q.col[e];
      if (j == i) continue;
      const double q = Q.val[e];
      d += q;
      for (std::size_t r = 0; r < columns; ++r) sums[r] += q * p.x[r][j];
    }
    for (std::size_t r = 0; r < columns; ++r) take_row_residual(p, d, p.x[r][i], p.b[r][i], sums[r]);
  }
}

// A single state: x_i = (b_i + Σ_{j≠i} Q_ij x_j) / A_ii, the diagonal A_ii = exit_i + Σ_{j≠i} Q_ij
// summed in the same pass and in the same order as system_diagonal, so the result is bit for bit that
// of the generic sweep. Transposed, x_i already holds its accumulated right-hand side. K > 0 is the
// number of columns known at compile time (the sums then live in registers), K = 0 any number.
// Forward, with p.measure, the row's residual is measured in the same pass (the sums of
// residual_inf, from 0, beside the sweep's, from b_i): every x_j it reads is final.
template <std::size_t K>
bool solve_single(const CsrView<double>& Q, const std::vector<double>& exit, int i, ColumnPointers& p,
                  std::size_t columns, bool transposed, std::vector<double>& scratch, std::vector<double>& own) {
  double d = exit[i];
  const std::int64_t begin = Q.row_begin[i], end = Q.row_begin[i + 1];
  if (transposed) {
    // x_i holds its right-hand side plus what its predecessors pushed: divide, then push x_i on to
    // the successors' right-hand sides (the row again, now in cache). The diagonal's sum is a chain
    // of dependent additions, which bounds this pass when it is not known already.
    if (p.diagonal) {
      d = p.diagonal[i];
    } else {
      for (std::int64_t e = begin; e < end; ++e)
        if (Q.col[e] != i) d += Q.val[e];
    }
    if (d == 0) return false;
    if constexpr (K > 0) {
      double xi[K];
      double* x[K];
      for (std::size_t r = 0; r < K; ++r) {
        x[r] = p.x[r];
        xi[r] = x[r][i] /= d;
      }
      for (std::int64_t e = begin; e < end; ++e) {
        const int j = Q.col[e];
        if (j == i) continue;
        const double q = Q.val[e];
        for (std::size_t r = 0; r < K; ++r) x[r][j] += q * xi[r];
      }
    } else {
      for (std::size_t r = 0; r < columns; ++r) p.x[r][i] /= d;
      for (std::int64_t e = begin; e < end; ++e) {
        const int j = Q.col[e];
        if (j == i) continue;
        for (std::size_t r = 0; r < columns; ++r) p.x[r][j] += Q.val[e] * p.x[r][i];
      }
    }
    return true;
  }
  const int* col = Q.col;
  const double* val = Q.val;
  if constexpr (K > 0) {
    double sums[K], mine[K];  // b_i + sum_j Q_ij x_j for the solve, sum_j Q_ij x_j for the residual
    const double* x[K];
    for (std::size_t r = 0; r < K; ++r) {
      sums[r] = p.b[r][i];
      mine[r] = 0.0;
      x[r] = p.x[r];
    }
    if (p.measure) {
      for (std::int64_t e = begin; e < end; ++e) {
        const int j = col[e];
        if (j == i) continue;
        const double q = val[e];
        d += q;
        for (std::size_t r = 0; r < K; ++r) {
          const double t = q * x[r][j];
          sums[r] += t;
          mine[r] += t;
        }
      }
    } else {
      for (std::int64_t e = begin; e < end; ++e) {
        const int j = col[e];
        if (j == i) continue;
        const double q = val[e];
        d += q;
        for (std::size_t r = 0; r < K; ++r) sums[r] += q * x[r][j];
      }
    }
    if (d == 0) return false;
    for (std::size_t r = 0; r < K; ++r) {
      const double xi = sums[r] / d;
      p.x[r][i] = xi;
      if (p.measure) take_row_residual(p, d, xi, p.b[r][i], mine[r]);
    }
  } else {
    for (std::size_t r = 0; r < columns; ++r) {
      scratch[r] = p.b[r][i];
      own[r] = 0.0;
    }
    for (std::int64_t e = begin; e < end; ++e) {
      const int j = col[e];
      if (j == i) continue;
      const double q = val[e];
      d += q;
      for (std::size_t r = 0; r < columns; ++r) {
        const double t = q * p.x[r][j];
        scratch[r] += t;
        own[r] += t;
      }
    }
    if (d == 0) return false;
    for (std::size_t r = 0; r < columns; ++r) {
      const double xi = scratch[r] / d;
      p.x[r][i] = xi;
      if (p.measure) take_row_residual(p, d, xi, p.b[r][i], own[r]);
    }
  }
  return true;
}

// A component of 2 .. kDenseLimit states as a dense m×m system (Aᵀ when transposed), its right-hand
// side b_C + Σ_{j∉C} Q_Cj x_j read in the same pass over the rows.
SolveStatus solve_dense(const CsrView<double>& Q, const std::vector<double>& exit, std::span<const int> members,
                        const ColumnPointers& p, std::size_t columns, bool transposed, SweepWorkspace& ws,
                        std::string& why) {
  const int m = static_cast<int>(members.size());
  for (int li = 0; li < m; ++li) ws.local[members[li]] = li;
  DenseBlock& block = ws.dense;
  block.clear(m, static_cast<int>(columns));
  for (int li = 0; li < m; ++li) {
    const int i = members[li];
    double d = exit[i];
    for (std::size_t r = 0; r < columns; ++r) ws.sums[r] = transposed ? p.x[r][i] : p.b[r][i];
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      const int j = Q.col[e];
      if (j == i) continue;
      const double q = Q.val[e];
      d += q;
      const int lj = ws.local[j];
      if (lj >= 0) {
        (transposed ? block.at(lj, li) : block.at(li, lj)) -= q;
      } else if (!transposed) {
        for (std::size_t r = 0; r < columns; ++r) ws.sums[r] += q * p.x[r][j];
      }
    }
    block.at(li, li) += d;
    for (std::size_t r = 0; r < columns; ++r) block.rhs(li, static_cast<int>(r)) = ws.sums[r];
  }
  for (int i : members) ws.local[i] = -1;
  const SolveStatus status = block.solve(why);
  if (status != SolveStatus::Converged) return status;
  for (int li = 0; li < m; ++li)
    for (std::size_t r = 0; r < columns; ++r) p.x[r][members[li]] = block.rhs(li, static_cast<int>(r));
  return SolveStatus::Converged;
}

// A larger component by UMFPACK on A_CC in sorted CSR (SystemBlock.hpp).
SolveStatus solve_sparse(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& scc, int c,
                         const ColumnPointers& p, std::size_t columns, bool transposed, SweepWorkspace& ws,
                         SweepCounts& counts, std::string& why) {
  const auto members = scc.members(c);
  const std::size_t m = members.size();
  ws.sparse.factorize(system_block(Q, exit, members, ws.local));
  if (ws.sparse.status() != SolveStatus::Converged) {
    why = ws.sparse.detail() + " on a component of " + std::to_string(m) + " states";
    return ws.sparse.status();
  }
  if (ws.sparse.reused_symbolic()) ++counts.sparse_reused;
  ws.block_rhs.resize(columns);
  ws.block_x.resize(m);
  for (std::size_t r = 0; r < columns; ++r) {
    std::vector<double>& rhs = ws.block_rhs[r];
    rhs.resize(m);
    for (std::size_t li = 0; li < m; ++li) {
      const int i = members[li];
      if (transposed) {
        rhs[li] = p.x[r][i];
        continue;
      }
      double s = p.b[r][i];
      for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
        if (scc.component[Q.col[e]] != c) s += Q.val[e] * p.x[r][Q.col[e]];
      rhs[li] = s;
    }
    if (const SolveStatus status = ws.sparse.solve(rhs.data(), ws.block_x.data(), transposed);
        status != SolveStatus::Converged) {
      why = "UMFPACK could not solve on a component of " + std::to_string(m) + " states";
      return status;
    }
    for (std::size_t li = 0; li < m; ++li) p.x[r][members[li]] = ws.block_x[li];
  }
  return SolveStatus::Converged;
}

// Asks for the row of the first state of the component kAhead steps on, so that its entries are on
// their way from memory while this one is solved. The sweep reads rows in the components' order, not
// in memory order: the adjoint's (predecessors first) mostly runs down through memory, row by row,
// which the hardware's prefetchers do not follow; on Task 1 at 12 robots (docs/performance.md) its
// sweep took 11 ms instead of 17 with this. always_inline: a function that only prefetches has no
// effect GCC must keep, and a call of it is removed as dead code.
[[gnu::always_inline]] inline void prefetch_ahead(const CsrView<double>& Q, const SccResult& scc, int step,
                                                  bool transposed) {
  constexpr int kAhead = 4;
  const int next = step + kAhead;
  if (next >= scc.count) return;
  const int c = transposed ? scc.count - 1 - next : next;
  const int i = scc.states[static_cast<std::size_t>(scc.begin[static_cast<std::size_t>(c)])];
  const std::int64_t b = Q.row_begin[i], e = Q.row_begin[i + 1];
  for (std::int64_t k = b; k < e; k += 16) __builtin_prefetch(Q.col + k);  // 16 ints to a 64-byte line
  for (std::int64_t k = b; k < e; k += 8) __builtin_prefetch(Q.val + k);
}

// The sweep proper, for K right-hand sides known at compile time (0: any number).
template <std::size_t K>
SolveStatus sweep(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& scc,
                  ColumnPointers& p, std::size_t columns, bool transposed, SweepWorkspace& ws,
                  SweepCounts& counts, std::string& why, const StopCondition* stop) {
  for (int step = 0; step < scc.count; ++step) {
    if ((step & 1023) == 0) poll(stop, "solving the chain");
    prefetch_ahead(Q, scc, step, transposed);
    const int c = transposed ? scc.count - 1 - step : step;
    const auto members = scc.members(c);
    const int m = static_cast<int>(members.size());

    if (m == 1) {
      ++counts.single;
      if (!solve_single<K>(Q, exit, members[0], p, columns, transposed, ws.sums, ws.own)) {
        why = "the diagonal of transient state " + std::to_string(members[0]) + " is 0 (it never leaves)";
        return SolveStatus::Singular;
      }
    } else {
      counts.largest = std::max(counts.largest, m);
      const SolveStatus status =
          m <= kDenseLimit ? solve_dense(Q, exit, members, p, columns, transposed, ws, why)
                           : solve_sparse(Q, exit, scc, c, p, columns, transposed, ws, counts, why);
      if (status != SolveStatus::Converged) return status;
      ++(m <= kDenseLimit ? counts.dense : counts.sparse);
      if (p.measure) measure_rows(Q, exit, members, p, columns, ws.own);
    }

    if (transposed && m > 1)  // push the solved values into the successors' right-hand sides (a single state pushed its own)
      for (const int i : members)
        for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
          const int j = Q.col[e];
          if (j != i && scc.component[j] != c)
            for (std::size_t r = 0; r < columns; ++r) p.x[r][j] += Q.val[e] * p.x[r][i];
        }
  }
  return SolveStatus::Converged;
}

}  // namespace

SolveStatus component_sweep(const CsrView<double>& Q, const std::vector<double>& exit, const SccResult& scc,
                            const Columns<double>& B, Columns<double>& X, bool transposed, SweepWorkspace& ws,
                            SweepCounts& counts, std::string& why, const StopCondition* stop, double* residual,
                            const double* diagonal) {
  const std::size_t columns = B.size();
  const auto n = static_cast<std::size_t>(Q.n);
  // Kept all −1 between components and solves; needed only by components of several states (a task
  // DAG has none: then no fresh pages for it).
  if (ws.local.size() != n && scc.count < Q.n) ws.local.assign(n, -1);
  ws.sums.resize(columns);
  ws.own.resize(columns);
  // Forward, every x_i is written before it is read (successors first), so X needs no zeros;
  // transposed, X starts as B and gathers the pushed values. Existing storage is reused.
  X.resize(columns);
  ColumnPointers p;
  for (std::size_t r = 0; r < columns; ++r) {
    if (transposed) X[r].assign(B[r].begin(), B[r].end());
    else X[r].resize(n);
    p.b.push_back(B[r].data());
    p.x.push_back(X[r].data());
  }
  counts = SweepCounts{};
  counts.largest = scc.count > 0 ? 1 : 0;
  p.measure = residual != nullptr && !transposed;
  p.diagonal = diagonal;
  SolveStatus status;
  switch (columns) {
    case 1: status = sweep<1>(Q, exit, scc, p, columns, transposed, ws, counts, why, stop); break;
    case 2: status = sweep<2>(Q, exit, scc, p, columns, transposed, ws, counts, why, stop); break;  // analyze's without a closed class
    case 3: status = sweep<3>(Q, exit, scc, p, columns, transposed, ws, counts, why, stop); break;  // analyze's
    default: status = sweep<0>(Q, exit, scc, p, columns, transposed, ws, counts, why, stop); break;
  }
  if (p.measure) *residual = p.worst;
  return status;
}

std::string describe_sweep(const SweepCounts& counts) {
  const long total = counts.single + counts.dense + counts.sparse;
  std::string text = std::to_string(total) + (total == 1 ? " component: " : " components: ") +
                     std::to_string(counts.single) + " single states in closed form";
  if (counts.dense > 0) text += ", " + std::to_string(counts.dense) + " by dense LU";
  if (counts.sparse > 0) {
    text += ", " + std::to_string(counts.sparse) + " by UMFPACK";
    if (counts.sparse_reused > 0) text += " (" + std::to_string(counts.sparse_reused) + " reusing its symbolic analysis)";
  }
  if (counts.dense + counts.sparse > 0) text += "; the largest " + std::to_string(counts.largest) + " states";
  return text;
}

}  // namespace mrsc::solver
