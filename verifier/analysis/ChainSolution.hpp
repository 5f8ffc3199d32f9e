// The two linear solves every exact answer comes from, shared by analyze and explain: forward
// absorption probabilities of every transient state, and the expected visits from the start.
#pragma once

#include "mrsc/verifier/analysis/TransientSystem.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <string>
#include <vector>

namespace mrsc {

template <class Scalar>
struct ChainSolution {
  TransientSystem<Scalar> sys;
  int start = -1;                          // the initial state's block index; -1 if it is trapped
  solver::Columns<Scalar> forward;         // [0] success, [1] failure, [2] trapped, per block state
  std::vector<Scalar> visits;              // expected rounds started in each block state
  std::string solver;
  double residual = 0.0;
  bool exact = false;
};

// Solves (I - Q) X = [b_success b_failure b_trapped] and (I - Q)^T v = e_start over the transient
// block. Throws AnalysisError when a solve does not converge or its residual is above the limit.
template <class Scalar>
ChainSolution<Scalar> solve_chain(const AbsorbingChain<Scalar>& chain, const solver::SolverOptions& options);

// One adjoint solve on a sub-block (explain's failure paths): v^T (I - Q) = e^T. The caller gives
// Q and exit of the sub-block. Throws AnalysisError as above.
std::vector<double> solve_visits(const solver::CsrMatrix<double>& Q, const std::vector<double>& exit,
                                 const std::vector<double>& entrance, const solver::SolverOptions& options);

}  // namespace mrsc
