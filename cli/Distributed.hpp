// A run of mrsc shared between processes: the MPI ranks of one job (mpirun -np K) and the shards of a
// job array (--shard I/K, put together by `mrsc merge`). Rank 0 alone prints; errors reach it.
#pragma once

#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/TrialCounts.hpp"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrsc::cli::dist {

// Called first in main: starts MPI when an MPI launcher started this process (mrsc built with
// MRSC_MPI); on every rank but 0, stdout goes to /dev/null. Throws InputError when a launcher
// started several processes and this binary has no MPI (each would do the whole run).
void start(int& argc, char**& argv);
void stop();  // last in main, on every rank

int rank();
int size();
inline bool root() { return rank() == 0; }

// A failure of one rank as every rank learns it: the exit code and what main prints for it.
struct Failure {
  int code = 0;
  int rank = 0;      // the lowest rank that failed
  std::string text;  // the stderr line(s)
  std::string json;  // the --json error object, or "" without --json
};

// Thrown on the ranks that did not fail when agree() learns that another one did.
class RankFailure : public std::exception {
public:
  explicit RankFailure(Failure f) : failure_(std::move(f)) {}
  const Failure& failure() const { return failure_; }
  const char* what() const noexcept override { return failure_.text.c_str(); }

private:
  Failure failure_;
};

// The one collective that keeps ranks from waiting for each other forever: every rank calls it at
// the same points (before each exchange of counts, and once when its command ends, or fails: main).
// `mine` is this rank's failure (code 0: none). Returns the failure of the failing rank at the lowest
// set_failure_position() (below), the lowest such rank, if any; after one, the ranks that failed have
// left, so no rank calls agree() again (agreed_failure()).
std::optional<Failure> agree(const Failure& mine);
// The failure an agree() learnt, if one did.
const std::optional<Failure>& agreed_failure();
// Where this rank is in a work of fixed order (a sweep's job number + 1; 0, the default: before any
// job). Of several ranks that fail, agree() picks the one at the lowest position, then the lowest rank:
// when every rank does its jobs in order, that is the failure one process doing them all meets first.
void set_failure_position(std::uint64_t position);

// Every rank's `text` onto rank 0, in rank order (the other ranks get an empty list). Call it only
// after an agree() that found no failure, on every rank.
std::vector<std::string> gather(const std::string& text);

// Refuses (InputError) a command that does not share its work between ranks when there are several.
void require_single_process(const std::string& command);

// --shard I/K: piece I (0 .. K-1) of K of a run's trials.
struct Shard {
  std::uint64_t index = 0, count = 1;
  bool whole() const { return count == 1; }
};
inline constexpr std::uint64_t kMaxShards = 1'000'000;
// "3/8"; InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

// The trials of a Monte Carlo run this process runs: its rank's part of its shard's part. Counts are
// summed over the ranks; what this process's shard did is kept for the part file. When another rank
// failed, combine() throws RankFailure, or StoppedError when that rank was stopped (time limit,
// signal), so that a stop is handled as a stop everywhere (synth -o writes the best so far).
class JobDistribution final : public mc::TrialDistribution {
public:
  explicit JobDistribution(Shard shard = {}) : shard_(shard) {}
  mc::TrialRange part(mc::TrialRange all, bool ordered_stop_rule) override;
  void combine(mc::TrialCounts& counts, mc::RunFlags& flags) override;

  Shard shard() const { return shard_; }
  mc::TrialRange shard_range() const { return shard_range_; }  // after part()
  std::uint64_t planned() const { return planned_; }           // every shard's trials together
  const mc::TrialCounts& counts() const { return counts_; }    // after combine(): the shard's, over every rank

private:
  mc::TrialCounts counts_;
  Shard shard_;
  mc::TrialRange shard_range_;
  std::uint64_t planned_ = 0;
};

}  // namespace mrsc::cli::dist
