// The solvable block of an absorbing chain: every transient state outside the closed classes (the
// non-absorbing bottom SCCs, where a trial is stuck forever), with its Q and exit probabilities.
#pragma once

#include "verifier/chain/AbsorbingChain.hpp"
#include "verifier/solver/Components.hpp"
#include "verifier/solver/SparseSystem.hpp"

#include <vector>

namespace mrsc {

template <class Scalar>
struct TransientSystem {
  std::vector<int> chain_of;        // block index -> chain state
  std::vector<int> block_of;        // chain state -> block index, or -1 inside a closed class
  solver::CsrMatrix<Scalar> Q;      // transient-to-transient within the block
  std::vector<Scalar> exit;         // 1 - sum_j Q_ij: absorption plus moves into closed classes
  std::vector<Scalar> to_trapped;   // one-round probability of moving into a closed class
  std::vector<std::vector<int>> closed_classes;  // chain states of each closed class
  std::vector<char> can_end;        // per chain state: success or failure is reachable from it
  // The strongly connected components of Q (successors first), from the one search over the chain
  // that also finds the closed classes: every solve of this system takes them instead of searching.
  solver::SccResult components;

  int size() const { return static_cast<int>(chain_of.size()); }
  int trapped_states() const;
};

// A closed class is a strongly connected component of the transient graph that no probability ever
// leaves: a trial that enters it never ends (stuck, docs/semantics.md). Every other transient state
// is eventually left, so I − Q over them is nonsingular and gives absorption probabilities, expected
// visits (for reach, which counts task states entered from ANY transient state) and expected rounds.
template <class Scalar>
TransientSystem<Scalar> transient_system(const AbsorbingChain<Scalar>& chain);

}  // namespace mrsc
