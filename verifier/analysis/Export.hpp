// Writes the compiled chain for other tools: PRISM's explicit-model files (.tra, .lab, .sta, .srew)
// and a Graphviz picture, so that `prism -importtrans` checks the same numbers (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/analysis/MomentChain.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <string>

namespace mrsc {

struct PrismFiles {
  std::string tra, lab, sta, srew;  // the paths written (srew: moment exports only)
  int states = 0;                   // every state written, absorbing and padding ones included
  std::int64_t transitions = 0;
  std::uint64_t tra_bytes = 0, lab_bytes = 0, sta_bytes = 0, srew_bytes = 0;  // the sizes written
  int steps_per_round = 1;          // PRISM steps per round: F<=K rounds is F<=K*steps_per_round in PRISM
};

// The round chain: states 0..n-1 are the chain's transient states in build order (the initial state
// is 0), n is success and n+1 is failure, both with a self-loop. Labels: init, success, failure, stuck
// (the chain states from which the trial cannot end: analyze's stuck_states). A row's self-loop is
// written as 1 - (the sum of the row's other entries), the exit rate mrsc solves with, so that PRISM's
// 1 - (self-loop) is that exit, moved by a few doubles where needed so that the row, added left to
// right in file order, sums to exactly 1.0 when some double does that (SelfLoop.hpp); with rationals
// (export --exact) every entry is the exact fraction. Each file is written whole or not at all
// (model/Files.hpp): InputError when one cannot be created, ResourceError when writing fails (a full
// disk); all are written before any is committed, so a failure while writing replaces none of them.
template <class Scalar>
PrismFiles write_prism(const Model& model, const AbsorbingChain<Scalar>& chain, const std::string& prefix);

// The moment chain (MomentChain.hpp, export --mid-round), padded so that every round takes exactly
// L = max_depth + 1 PRISM steps: state 0 is the trial's first moment, moments keep their order, and
// a round that goes on enters the next round start through copies of it (its labels) at step L.
// Labels: init, success, failure, stuck and one per task state (its name, or task_<index> when the
// name is not a PRISM identifier or is taken); .sta: (task, end, stuck, n_<istate>...); .srew: the reward
// structure "rounds", 1 at every round start. Written whole or not at all, as write_prism.
template <class Scalar>
PrismFiles write_prism_moments(const Model& model, const AbsorbingChain<Scalar>& chain, const MomentChain<Scalar>& moments,
                               const std::string& prefix);

// The PRISM label of each task state in write_prism_moments.
std::vector<std::string> prism_task_labels(const Model& model);
// The PRISM label of each message the chain records as sent (AbsorbingChain::tracked_messages):
// "sent_c0", or "sent_<bit>" when the name is no PRISM identifier; none taken by task_labels.
std::vector<std::string> prism_sent_labels(const Model& model, const std::vector<MessageId>& tracked, const std::vector<std::string>& task_labels);

// A DOT graph of the chain; refuses (InputError) chains with more than max_states states. Returns the
// bytes written.
template <class Scalar>
std::uint64_t write_dot(const Model& model, const AbsorbingChain<Scalar>& chain, const std::string& path, int max_states = 500);

}  // namespace mrsc
