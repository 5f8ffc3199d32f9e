// The trial moment by moment (docs/exact-analysis.md, "Properties"): a Markov chain with one state per
// round start and per task state entered in the middle of a round, built from a chain with tracked moves.
#pragma once

#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <cstdint>
#include <vector>

namespace mrsc {

// Moments of a trial (docs/semantics.md): a round starts (the chain's state: task state and counts);
// during step 5 s_cur enters a task state (one moment per move); the trial ends in success or failure
// and that last moment lasts for ever. Node i < chain.size() is the round start of chain state i. A
// round's moments form a tree under its round start (one node per sequence of task states entered so
// far), so the probabilities of its edges are ratios of the chain's per-round move probabilities
// and every path through the tree has exactly the probability the chain gives that round's course.
// When a later round can start in the initial chain state again, the trial's first moment is one
// more round-start node (index >= chain.size(), the same edges), so that `init` holds only there.
template <class Scalar>
struct MomentChain {
  enum class Kind : std::uint8_t { RoundStart, MidRound, Success, Failure };

  std::vector<Kind> kind;
  std::vector<StateId> task;  // s_cur: the task state entered; for Success the terminal, for Failure where it failed
  std::vector<int> round;     // the chain state whose round this moment is in (its robot counts apply)
  std::vector<int> depth;     // task states entered so far in this round (0 at a round start and at ends)
  // sent(c) labels, when the chain tracks messages (AbsorbingChain::sent): the tracked messages sent
  // in the latest round whose step 3 has happened (the previous round at a round start, this round
  // in the middle of a round and at its end). Empty when the chain tracks none.
  std::vector<std::uint32_t> sent;
  // With sent labels, the mid-round moments of a round are told apart by what the round sent as
  // well; coarse[i] is one node of i's class when they are not (the same round, the same task states
  // entered), so that `stuck` means what it means without sent(c) (moment_stuck). Empty otherwise.
  std::vector<int> coarse;
  SparseRows<Scalar> next;    // ended moments have no row here: they repeat for ever
  int initial = 0;            // the trial's first moment
  int round_starts = 0;       // = chain.size(): node i < round_starts is chain state i's round start
  int max_depth = 0;          // the most task states entered in one round before it ends or goes on

  int size() const { return static_cast<int>(kind.size()); }
  bool starts_round(int i) const { return kind[static_cast<std::size_t>(i)] == Kind::RoundStart; }
  bool ended(int i) const { return kind[static_cast<std::size_t>(i)] == Kind::Success || kind[static_cast<std::size_t>(i)] == Kind::Failure; }
};

// Builds the moment chain from a chain built with BuildOptions::track_rules (which records the task
// states each round passes through). Ended moments are one per (success or failure, task state,
// robot counts of the round). Throws AnalysisError if the chain's moves were not tracked, or if a
// round's recorded moves do not add up to its transition probabilities (an internal check).
template <class Scalar>
MomentChain<Scalar> build_moment_chain(const AbsorbingChain<Scalar>& chain);

// Per node: no ended moment is reachable from it (every continuation of the trial never ends).
template <class Scalar>
std::vector<char> moment_stuck(const MomentChain<Scalar>& moments);

}  // namespace mrsc
