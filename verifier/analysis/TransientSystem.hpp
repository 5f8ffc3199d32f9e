// The solvable block of an absorbing chain: every transient state outside the closed classes (the
// non-absorbing bottom SCCs, where a trial is stuck forever), with its Q and exit probabilities.
#pragma once

#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <vector>

namespace mrsc {

template <class Scalar>
struct TransientSystem {
  std::vector<int> chain_of;        // block index -> chain state
  std::vector<int> block_of;        // chain state -> block index, or -1 inside a closed class
  // Q, transient-to-transient within the block, as a view: of the chain's own transitions when there is
  // no closed class in doubles (the block is then the whole chain, and a copy of a million
  // transitions costs 12 bytes each and the first touch of its pages), else of `own`, the block's
  // copy (rationals: always the copy, which the rational solver takes). Valid while the chain lives;
  // a TransientSystem can be moved (vectors keep their storage) but not copied.
  solver::CsrView<Scalar> Q;
  solver::CsrMatrix<Scalar> own;
  std::vector<Scalar> exit;         // 1 - sum_j Q_ij: absorption plus moves into closed classes
  std::vector<Scalar> to_trapped;   // one-round probability of moving into a closed class
  std::vector<std::vector<int>> closed_classes;  // chain states of each closed class
  std::vector<char> can_end;        // per chain state: success or failure is reachable from it
  // The strongly connected components of Q (successors first), from the one search over the chain
  // that also finds the closed classes: every solve of this system takes them instead of searching.
  solver::SccResult components;

  int size() const { return static_cast<int>(chain_of.size()); }
  int trapped_states() const;

  TransientSystem() = default;
  TransientSystem(TransientSystem&&) noexcept = default;
  TransientSystem& operator=(TransientSystem&&) noexcept = default;
  TransientSystem(const TransientSystem&) = delete;  // Q would view the original's copy
  TransientSystem& operator=(const TransientSystem&) = delete;
};

// A closed class is a strongly connected component of the transient graph that no probability ever
// leaves: a trial that enters it never ends (stuck, docs/semantics.md). Every other transient state
// is eventually left, so I − Q over them is nonsingular and gives absorption probabilities, expected
// visits (for reach, which counts task states entered from ANY transient state) and expected rounds.
template <class Scalar>
TransientSystem<Scalar> transient_system(const AbsorbingChain<Scalar>& chain);

}  // namespace mrsc
