// Sound bounds of the probability of reaching a goal in an interval Markov chain: the least and the
// greatest value over every chain whose rows lie in the intervals (docs/exact-analysis.md, bounds).
#pragma once

#include <cstdint>
#include <vector>

namespace mrsc::solver {

// Transient states 0..n-1, rows in CSR form; every entry of row i is an interval [lo, hi] of the
// probability of one step to `to` (a transient state, possibly i itself), to the goal, or to the
// rest (absorbing, value 0). Every point chain of interest has rows p with lo <= p <= hi, sum 1.
struct IntervalChain {
  int n = 0;
  std::vector<std::int64_t> begin{0};
  std::vector<int> to;
  std::vector<double> lo, hi;
  std::vector<double> goal_lo, goal_hi;  // one per state
  std::vector<double> rest_lo, rest_hi;
};

struct ImcBounds {
  // low[i] <= min over the interval chains of P(reach goal from i); high[i] >= the max. Rigorous:
  // every floating-point step is rounded outward, and every candidate is verified (see ImcReach.cpp).
  std::vector<double> low, high;
  int components = 0;       // strongly connected components solved
  int verified_closed = 0;  // single-state components whose closed form passed its check
  int iterated = 0;         // components (or failed checks) solved by monotone iteration
  bool converged = true;    // every iteration met its tolerance (else the bounds are sound but looser)
};

// Min and max of the reach probability over the interval chain. The optimal row distribution for
// given successor values is the greedy one (every successor its low, the remaining mass to the
// lowest-valued, for the min, or highest-valued, for the max, successors up to their high); the
// chain's components are solved successors first, a single state in closed form (checked), a larger
// component by Gauss-Seidel iteration from below (min) and from above (max), which is sound at every
// sweep. max_sweeps bounds the iteration per component.
ImcBounds imc_reach_bounds(const IntervalChain& chain, int max_sweeps = 100000);

// The row's optimum for given values (exposed for the tests): the least (maximize = false) or the
// greatest value of sum_j p_j v_j over the row's polytope, rounded outward (down for the min, up for
// the max). v holds the transient states' values; the goal counts 1 and the rest 0.
double imc_row_value(const IntervalChain& chain, int i, const std::vector<double>& v, bool maximize);

}  // namespace mrsc::solver
