// Guaranteed bounds of P(success), P(failure) and E[rounds] over a box of parameter values: the interval
// chain relaxed to an interval Markov chain, refined by branch and bound (docs/exact-analysis.md, bounds).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Gradient.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/chain/Interval.hpp"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace mrsc {

struct ProbabilityBounds {
  double low = 0.0, high = 1.0;
};

// Bounds of E[rounds]; +infinity stands for "infinite" (low: at every point of the box P(stuck) > 0;
// high: no finite bound was proved, as when P(stuck) may be > 0 somewhere).
struct RoundsBounds {
  double low = 0.0, high = std::numeric_limits<double>::infinity();
};

// Bounds valid at every point of one box: P(success), P(failure) and E[rounds] of the interval chain's
// initial state over every interval Markov chain in its intervals (a relaxation of the parametric chain).
struct ChainBounds {
  ProbabilityBounds success, failure;
  RoundsBounds rounds;
  int states = 0;
  bool converged = true;  // every component iteration met its tolerance (else sound but looser)
};

// Builds build_chain<Interval> over `box` (the model's probabilities enclosed over it) and bounds
// the initial state's reach of success and of failure with imc_reach_bounds, its E[rounds] with
// imc_rounds_bounds.
ChainBounds interval_chain_bounds(const Model& model, const ParameterBox& box, BuildOptions build);

// The exact values at one point: E[rounds] is +infinity when P(stuck) > 0 there.
struct BoxValue {
  double p_success = 0.0, p_failure = 0.0, expected_rounds = 0.0;
};

// What branch and bound needs from a model: the exact P(success), P(failure), E[rounds] at a point,
// and sound bounds over a box. The model wiring (set the parameters, analyze; interval_chain_bounds) is the
// caller's, so the search is tested on functions whose extremes are known.
struct BoxProblem {
  std::function<BoxValue(const std::vector<double>& point)> exact;
  std::function<ChainBounds(const ParameterBox& box)> enclose;
};

// The problem whose parameters are rule probabilities (the gradient's RuleRef): the exact value by
// analyze (options' double solver) on a copy of the model with those rules set to the point, the
// bounds by the interval chain with those rules ranging over the box.
BoxProblem rule_box_problem(const Model& model, const std::vector<RuleRef>& rules, const AnalysisOptions& options);

// The problem whose parameters are the model's named ones (ids into model.parameters, one per box
// dimension; the others stay at their current values): the exact value by set_parameter_values and
// analyze, the bounds by the interval chain with every expression enclosed over the box. Throws
// InputError for a population world with parameters (not supported).
BoxProblem named_box_problem(const Model& model, const std::vector<int>& parameters, const AnalysisOptions& options);

struct BoxPoint {
  std::vector<double> point;
  double p_success = 0.0, p_failure = 0.0, expected_rounds = 0.0;
};

struct BoxBoundsOptions {
  double gap = 1e-3;               // --bound-gap
  const StopCondition* stop = nullptr;  // --time-limit, signals
  int max_boxes = 200000;
  // The second pass refines E[rounds] to rounds_gap relative (--rounds-gap; see bound_over_box) and
  // adds at most max_rounds_boxes boxes; 0 skips it (the bounds are then the first pass's boxes').
  double rounds_gap = 1e-2;
  int max_rounds_boxes = 2000;
};

struct BoxBoundsResult {
  ProbabilityBounds success, failure;  // valid at every point of the box
  BoxPoint worst, best;  // the evaluated points with the lowest and the highest exact P(success)
  double gap_low = 1.0, gap_high = 1.0;  // worst - success.low, success.high - best
  int boxes = 0;         // leaf boxes at the end
  int evaluations = 0;   // exact point evaluations
  bool reached = false;  // both gaps <= options.gap
  bool converged = true; // every interval chain's iteration met its tolerance
  double seconds = 0.0;
  // E[rounds]: valid at every point of the box (+infinity as in RoundsBounds), the evaluated points
  // with the lowest and the highest exact E[rounds], the relative gaps (lowest - low) / max(1, lowest)
  // and (high - highest) / max(1, highest) (0 when both sides are infinite, +infinity when only the
  // bound is), and whether both are <= options.rounds_gap.
  RoundsBounds rounds;
  BoxPoint rounds_lowest, rounds_highest;
  double rounds_gap_low = 1.0, rounds_gap_high = 1.0;
  bool rounds_reached = false;
  int rounds_boxes = 0;  // boxes the second pass added
};

// Branch and bound: the box's corners and centre evaluated exactly; repeatedly the leaf box with the
// lowest lower bound (or the highest upper bound, whichever side's gap is larger) split in two along
// its widest dimension (relative to the whole box), each half bounded (and its bounds intersected with
// its parent's, which hold on it too) and its centre evaluated; until both gaps are <= options.gap, the
// time limit, or max_boxes. Then a second pass does the same for E[rounds] with its relative gaps and
// options.rounds_gap, at most max_rounds_boxes more boxes. The bounds are the min (max) over the leaves, which cover the
// box: sound at every stop.
BoxBoundsResult bound_over_box(const BoxProblem& problem, const ParameterBox& box, const BoxBoundsOptions& options);

}  // namespace mrsc
