// The integer counts of a set of Monte Carlo trials, and how a run's trials are split between the
// processes of a job (MPI ranks, --shard): sums of integers, so any split adds up to the same run.
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstdint>
#include <vector>

namespace mrsc::mc {

__extension__ using u128 = unsigned __int128;

// Adding two is exact and order-free: what lets threads, ranks and shards give one run's numbers.
struct TrialCounts {
  std::uint64_t trials = 0, successes = 0, failures = 0, timeouts = 0, stuck = 0;
  std::uint64_t ended = 0;
  u128 rounds_sum = 0, rounds_squares = 0;  // over ended trials
  std::uint64_t rounds_simulated = 0;
  std::vector<std::uint64_t> reached, ended_in;  // by StateId

  TrialCounts() = default;
  explicit TrialCounts(int states)
      : reached(static_cast<std::size_t>(states), 0), ended_in(static_cast<std::size_t>(states), 0) {}

  void add(const TrialCounts& o);

  // As 64-bit words (the 128-bit sums as four 32-bit limbs each), so that a word-wise sum over
  // fewer than 2^32 processes, with to_counts() carrying the limbs, is the exact sum of the counts.
  std::vector<std::uint64_t> to_words() const;
  static TrialCounts from_words(const std::vector<std::uint64_t>& words, int states);
  static std::size_t word_count(int states);
};

// Trial indices [first, last).
struct TrialRange {
  std::uint64_t first = 0, last = 0;
  std::uint64_t size() const { return last - first; }
  bool operator==(const TrialRange&) const = default;
};

// Piece `index` of `count` contiguous, near-equal pieces of `all` (sizes differ by one at most).
TrialRange split_range(TrialRange all, std::uint64_t index, std::uint64_t count);

// What a process's share of a run reports besides its counts, combined over the processes.
struct RunFlags {
  int threads = 0;                     // worker threads started: summed
  bool interrupted = false;            // stopped early (time limit, signal): any
  bool interrupted_by_signal = false;  // any
};

// How the trials of one run are split between processes. Without one (SimulationOptions::distribution
// null) the process runs them all. Trial i draws from trial_stream(seed, i) wherever it runs.
class TrialDistribution {
public:
  virtual ~TrialDistribution() = default;
  // The trials this process runs, out of `all`. May throw InputError (a run that cannot be split).
  virtual TrialRange part(TrialRange all, bool ordered_stop_rule) = 0;
  // Called once, on the thread that called simulate(), with this process's counts and flags:
  // replaces them by those of the whole run (or keeps them, for a shard written to a file).
  virtual void combine(TrialCounts& counts, RunFlags& flags) = 0;
};

}  // namespace mrsc::mc
