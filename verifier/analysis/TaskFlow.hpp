// The probability that a trial moves along each task edge (the task DAG's flow), from the expected
// visits of a chain built with BuildOptions::track_rules: the numbers on `analyze --dot`'s edges.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <vector>

namespace mrsc {

// One task edge with P(the trial moves along it). The task is a DAG, so an edge is taken at most
// once per trial and the expected number of traversals is this probability.
struct EdgeFlow {
  StateId from = -1, to = -1;
  double p = 0.0;
};

// Every edge of model.task.edges, in file order (p = 0 where no trial takes it). A round from chain
// state i makes its moves as a segment of (act, entered) steps, whether it then goes on, succeeds or
// fails; consecutive entered states are task edges, the first leaving the round's task state. So the
// flow on (u, w) is sum_i v_i * P(the round from i steps from u to w), v the expected visits.
// `chain` must be built with track_rules (else there are no segments: AnalysisError); a step along
// a pair that is not a task edge is an internal inconsistency (AnalysisError).
std::vector<EdgeFlow> edge_flows(const Model& model, const AbsorbingChain<double>& chain, const ChainSolution<double>& solution);

}  // namespace mrsc
