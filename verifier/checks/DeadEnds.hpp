// Dead ends of a controller: task states it can never move forward, task edges no rule can take
// (static), and the closed classes of the exact chain with a shortest witness path (Section 4.1).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"
#include "mrsc/verifier/checks/Finding.hpp"

#include <vector>

namespace mrsc {

// How each task edge (u, v) can be taken, from ControllerReach's choosable actions. At the start of a
// round: an action a robot can choose in u has P(u, a, v) > 0. Mid-round (two or more robots only): an
// action chosen in a proper ancestor w of u is applied after earlier actions of the round moved the
// task on to u (semantics.md, step 5), and has P(u, a, v) > 0.
struct TaskProgress {
  std::vector<char> edge_at_start;  // per model.task.edges index
  std::vector<char> edge_mid_round;
  std::vector<StateId> dead_ends;   // reachable non-terminal states with no edge takeable at round start
  bool success_possible = false;    // some terminal is reachable from the start over takeable edges
};

TaskProgress task_progress(const Model& model, const ControllerReach& reach);

// A closed class of the chain (a bottom strongly connected component that is not absorbing): a trial
// that enters it never ends.
struct StuckClass {
  std::vector<int> members;         // chain states
  std::vector<StateId> task_states; // their task states, ascending
  std::vector<WitnessStep> witness; // a shortest path of rounds from chain.initial into the class
};

struct StuckReport {
  std::vector<StuckClass> classes;  // the first max_classes, ordered by witness length
  int total_classes = 0;
  bool success_reachable = false;   // some reachable chain state has a positive one-round success
};

// Instantiated for double and mpq_class: in doubles a positive entry is certainly positive, but a
// tiny one can underflow to 0, so "no success" or a closed class is only certain on the rationals.
template <class Scalar>
StuckReport stuck_classes(const Model& model, const AbsorbingChain<Scalar>& chain, int max_classes);

}  // namespace mrsc
