// The compiled absorbing Markov chain: transient states (task state, count vector), one round per
// step, and two absorbing states, success and failure. Plain data; built by build_chain().
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/verifier/chain/ApplyStage.hpp"
#include "mrsc/verifier/chain/MemoryBudget.hpp"
#include "mrsc/verifier/chain/RoundKernel.hpp"
#include "mrsc/util/HugePages.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mrsc {

template <class Scalar>
struct SparseRows {
  std::vector<std::int64_t> begin{0};  // row i is [begin[i], begin[i+1])
  BigVector<int> index;    // in huge pages once big: the build writes each page once (HugePages.hpp)
  BigVector<Scalar> value;
};

template <class Scalar>
struct AbsorbingChain {
  int robots = 0;
  int istates = 0;  // the controller's internal state values
  int roles = 1;    // the world's roles (WorldFunctions::role_count; 1 in a task-graph world)
  std::vector<std::string> role_names;  // by role, where roles matter; empty otherwise
  int initial = 0;  // the initial chain state: (start, all robots in the initial internal state)

  // Per transient chain state.
  std::vector<StateId> task_state;
  // Flat: classes() per state, robots per class c = role * istates + internal state (per class
  // representative when lumped; roles = 1 in a task-graph world, so then c is the internal state).
  BigVector<std::uint32_t> counts;
  // IStateLumping: representative[s][m] is the internal state m's robots are counted under in task
  // state s; empty when nothing is lumped (then every count is that internal state's own).
  std::vector<std::vector<IStateId>> representative;
  // sent(c) labels (BuildOptions::track_sent): bit k of sent[i] says message tracked_messages[k]
  // was sent in the round that led to chain state i (0 for the initial state). Empty when untracked;
  // when tracked, chain states that differ only in it are distinct states.
  std::vector<MessageId> tracked_messages;
  std::vector<std::uint32_t> sent;
  std::vector<Scalar> to_success;     // one-round probability of success
  std::vector<Scalar> to_failure;     // one-round probability of failure

  SparseRows<Scalar> transitions;   // Q: transient -> transient, rows by source
  SparseRows<Scalar> success_at;    // index = terminal task state id; sums to to_success
  SparseRows<Scalar> entries;       // index = task state id entered during the round (for reach)
  // Failure attribution (--explain only): index = act rule, paired with the task state where the
  // failing action was applied and the moves of the round before it.
  std::vector<std::int64_t> failure_begin{0};
  std::vector<FailureSource<Scalar>> failure_sources;
  // Also --explain only: the rounds that move the task, with their moves (segments), per state.
  struct Move {
    int to = -1;       // the chain state the round ends in
    int segment = 0;   // the moves made (never empty here)
    Scalar p{};
  };
  std::vector<std::int64_t> move_begin{0};
  std::vector<Move> moves;
  std::vector<std::int64_t> success_begin{0};
  std::vector<RoundEnd<Scalar>> successes;     // terminal reached, with the round's moves
  std::vector<std::vector<PathStep>> segments;  // segment id -> moves

  double build_seconds = 0.0;
  KernelStats kernel;

  int size() const { return static_cast<int>(task_state.size()); }
  std::int64_t transition_count() const { return static_cast<std::int64_t>(transitions.value.size()); }
  int classes() const { return roles * istates; }
  const std::uint32_t* counts_of(int i) const { return &counts[static_cast<std::size_t>(i) * static_cast<std::size_t>(classes())]; }
  // exit_i = 1 - sum_j Q_ij, the one-round absorption probability, summed exactly from its parts.
  Scalar exit(int i) const { return to_success[static_cast<std::size_t>(i)] + to_failure[static_cast<std::size_t>(i)]; }
};

struct BuildOptions {
  std::uint64_t max_states = 10'000'000;  // --max-states: a LimitError when exceeded
  std::uint64_t max_transitions = 0;      // a LimitError past this many transitions; 0 = no limit
  bool track_rules = false;               // attribute failures to Act rules (--explain)
  bool iid_path = true;                   // the O(N) one-active-class walk (tests turn it off)
  // Memory the chain may take (MemoryBudget.hpp): a LimitError beyond it; 0 = none. The default is
  // 60% of the machine's memory, so a chain too big for it stops with a message, not the OOM killer.
  std::uint64_t max_memory = default_chain_memory_budget();
  bool lump = true;                       // count robots per internal-state class (--no-lumping turns it off)
  const RuleParameters* parameters = nullptr;  // for build_chain<Dual>: the gradient's parameters
  const WorldFunctions* world = nullptr;       // world functions instead of the model's own (e.g. FreeRunning)
  // Messages whose sending the chain records (AbsorbingChain::sent), for sent(c) in mrsc query; at most 16.
  std::vector<MessageId> track_sent;
  // --time-limit and SIGINT/SIGTERM: polled as states are explored (StoppedError), with progress.
  const StopCondition* stop = nullptr;
  // Threads computing the rounds (0: every hardware thread; 1: this one). The chain is the same for
  // any number, state for state and bit for bit: rounds are computed ahead in batches and committed
  // in state order. Chains of rational functions (RatFun) use one thread.
  int threads = 1;
  // The threads share the batches once a batch's rounds take this long (by the rounds so far): a
  // small chain is not worth starting threads for. Tests set 0, to share every batch.
  double share_after_seconds = 1e-3;
};

// Builds the chain of the model's controller with model.robots robots, exploring only states
// reachable from the initial state. Throws LimitError past max_states, AnalysisError when a round's
// distribution does not sum to 1 (an internal check), InputError when the model has no controller.
template <class Scalar>
AbsorbingChain<Scalar> build_chain(const Model& model, const BuildOptions& options);

// The name of count k of a chain state in exports: "m0" for an internal state, "Red_m0" for a
// class (role, internal state) where roles matter.
template <class Scalar>
std::string class_name(const Controller& c, const AbsorbingChain<Scalar>& chain, int k) {
  const std::string& m = c.istates.name(k % chain.istates);
  return chain.role_names.empty() ? m : chain.role_names[static_cast<std::size_t>(k / chain.istates)] + "_" + m;
}

// "(S1, m0:3 m1:5)": a chain state for messages and exports.
template <class Scalar>
std::string describe_state(const Model& model, const AbsorbingChain<Scalar>& chain, int i);

}  // namespace mrsc
