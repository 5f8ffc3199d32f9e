// Sound bounds of the expected number of steps to absorption (E[rounds]) in an interval Markov chain:
// the least and the greatest value over every chain whose rows lie in the intervals (docs/exact-analysis.md).
#pragma once

#include "mrsc/verifier/solver/ImcReach.hpp"

#include <vector>

namespace mrsc::solver {

struct ImcRoundsBounds {
  // low[i] <= min over the interval chains of E[steps from i until the goal or the rest]; high[i] >=
  // the max. Either may be +infinity: low when every chain in the intervals keeps some mass forever
  // (P(stuck) > 0 for all of them), high when some may (or when no finite bound could be proved).
  std::vector<double> low, high;
  int components = 0;
  int certified = 0;     // component sides whose candidate passed its fixpoint check
  int iterated = 0;      // component sides (min) left to monotone iteration from 0
  int unbounded = 0;     // components whose upper bound is infinite
  bool converged = true; // every min-side iteration met its tolerance (else sound but looser)
};

// The goal and the rest of `chain` are both absorbing (value 0); every step from a transient state
// counts 1. Rigorous: the lower bound is a value iteration from 0 (or a candidate x with F_min(x) >= x),
// the upper bound a candidate x with F_max(x) <= x, every product and sum rounded outward; states
// that may reach an end component of the IMC get an infinite upper bound, states whose greatest
// probability of absorption is below 1 an infinite lower bound. max_sweeps bounds the iteration per
// component.
ImcRoundsBounds imc_rounds_bounds(const IntervalChain& chain, int max_sweeps = 100000);

// The Bellman operator of one row, rounded outward (exposed for the tests): 1 + the least
// (maximize = false, rounded down) or the greatest (rounded up) value of sum_j p_j v_j over the
// row's polytope, the goal and the rest counting 0. v may hold +infinity.
double imc_rounds_row_value(const IntervalChain& chain, int i, const std::vector<double>& v, bool maximize);

}  // namespace mrsc::solver
