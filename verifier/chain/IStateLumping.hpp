// Lumping internal states: in each task state, the coarsest partition of the internal states whose
// robots behave identically from then on; the chain counts robots per class (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/ApplyStage.hpp"
#include "mrsc/verifier/chain/RobotOutcomes.hpp"

#include <cstdint>
#include <vector>

namespace mrsc {

// representative[s][m]: the smallest internal state of m's class in task state s. Robots are
// exchangeable (docs/semantics.md draws the order of the robots uniformly), so a count vector that
// only records how many robots are in each class is an exact lumping of the chain when the classes
// are a bisimulation: m ~ m' in s iff in every task state s' the task can be in from s on (s itself
// included), for every relevant message set S, m and m' have the same distribution over (class of
// the new internal state, act type, relevant message sent).
struct IStateLumping {
  std::vector<std::vector<IStateId>> representative;  // empty when nothing merges anywhere
  int merged = 0;                                     // sum over task states of (values - classes)

  bool trivial() const { return representative.empty(); }
  // out[r] = robots of n whose class has representative r; 0 elsewhere. out may alias n.
  void canonicalize(StateId s, const std::uint32_t* n, std::uint32_t* out, std::size_t istates) const;
};

// Computes the partitions by refinement (from one class per task state down to the coarsest
// bisimulation), comparing the kernel's own outcome distributions, so act types (rule indices under
// --explain) and gradient parameters (Dual numbers with their derivatives) must match too.
template <class Scalar>
IStateLumping lump_istates(const Model& model, RobotOutcomes<Scalar>& outcomes, EffectTable<Scalar>& effects);

}  // namespace mrsc
