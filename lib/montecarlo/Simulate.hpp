// The Monte Carlo engine (the dissertation's Fig. 4.2, "probabilistic microscopic model"): many
// independent trials of docs/semantics.md on several threads, with the results' confidence intervals.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/model/Underflow.hpp"
#include "mrsc/montecarlo/CompiledModel.hpp"
#include "mrsc/montecarlo/Interval.hpp"
#include "mrsc/montecarlo/Trial.hpp"
#include "mrsc/montecarlo/TrialCounts.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc::mc {

// When a run stops.
enum class StopRule {
  Trials,     // exactly SimulationOptions::trials trials
  Hoeffding,  // hoeffding_trials(precision, confidence) trials, fixed before the run: the guarantee holds
  Paper,      // the dissertation's rule: stop once the estimate changed by less than `precision`
              // between two checks kPaperBatch trials apart. NO coverage guarantee.
};
std::string_view stop_rule_name(StopRule rule);  // "trials", "hoeffding", "paper"

inline constexpr std::uint64_t kMaxTrials = 1'000'000'000'000ULL;  // 10^12
inline constexpr int kDefaultMaxRounds = 100000;
inline constexpr int kMaxMaxRounds = 1'000'000'000;
inline constexpr std::uint64_t kDefaultTrials = 10000;
inline constexpr std::uint64_t kDefaultSeed = 1;
inline constexpr std::uint64_t kPaperBatch = 1000;  // trials between two checks of StopRule::Paper
inline constexpr double kPaperMinPrecision = 1e-6;  // so that the paper rule stops within 10^9 trials

struct SimulationProgress {
  std::uint64_t trials_done = 0;    // finished so far (not necessarily a prefix of the trial indices)
  std::uint64_t trials_target = 0;  // 0 when not known in advance (StopRule::Paper)
  std::uint64_t successes = 0;      // among trials_done
  double seconds = 0.0;
};

struct SimulationOptions {
  StopRule stop = StopRule::Trials;
  std::uint64_t trials = kDefaultTrials;  // StopRule::Trials: 1 .. kMaxTrials
  double precision = 0.01;                // Hoeffding: the half-width E; Paper: epsilon
  double confidence = 0.95;               // of every interval, strictly between 0 and 1
  IntervalMethod interval = IntervalMethod::Wilson;
  std::uint64_t seed = kDefaultSeed;
  int threads = 0;                        // 0: every hardware thread; more than max_threads() are clamped
  int max_rounds = kDefaultMaxRounds;     // a trial not ended after this many rounds is a timeout
  // Called on the calling thread about every progress_interval seconds while the run lasts.
  std::function<void(const SimulationProgress&)> progress;
  double progress_interval = 0.25;
  // --time-limit and SIGINT/SIGTERM: when it asks to stop, the workers finish their current trial and
  // the result covers the trials done so far, marked `interrupted` (nothing is thrown).
  const StopCondition* stop_condition = nullptr;
  // Null: this process runs every trial. Otherwise it runs distribution->part() of them and the result
  // is over the counts distribution->combine() gives (the whole run's, over MPI ranks).
  TrialDistribution* distribution = nullptr;
};

// The number of trials a run plans (kMaxTrials for the paper rule, which stops on its own).
std::uint64_t planned_trials(const SimulationOptions& options);

// The most worker threads a run starts: 4 per hardware thread (at least 4). More only cost memory.
int max_threads();

// Throws InputError naming the option (by its command-line name) when a value is out of range.
void validate(const SimulationOptions& options);

struct SimulationResult {
  // What was run.
  int robots = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  int max_rounds = 0;
  StopRule stop = StopRule::Trials;
  double precision = 0.0;  // Hoeffding / Paper
  double confidence = 0.0;

  // Counts: trials = successes + failures + timeouts. Every estimate has `trials` as denominator.
  std::uint64_t trials = 0;
  std::uint64_t successes = 0;
  std::uint64_t failures = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t stuck = 0;  // the timeouts that sat in a dead state (CompiledModel::dead): never ending

  ProportionInterval p_success;
  ProportionInterval p_failure;
  ProportionInterval p_timeout;
  MeanInterval rounds;  // rounds to end over the trials that ended (successes and failures)

  std::vector<std::uint64_t> reached;   // by StateId: trials that reached the state
  std::vector<std::uint64_t> ended_in;  // by StateId: successful trials whose terminal state it is

  std::uint64_t rounds_simulated = 0;  // over all trials, timeouts included (robot-rounds = this * robots)
  double seconds = 0.0;                // wall-clock time: the one field that is not reproducible

  // The run was stopped before its planned trials (SimulationOptions::stop_condition): the counts and intervals
  // are those of the `trials` done, whichever they were; `stopped_by` is the StopCondition's message.
  // simulate(const Model&) only: a probability the model states below the smallest normal double,
  // which the trials draw with as 0 (model/Underflow.hpp).
  std::optional<TinyProbability> tiny_probability;

  bool interrupted = false;
  bool interrupted_by_signal = false;  // SIGINT/SIGTERM, else the time limit
  std::string stopped_by;

  double reach_fraction(StateId s) const;
  double terminal_fraction(StateId s) const;
};

// Same options and seed give bit-identical results (every field but `seconds`) for any thread
// count: trial i draws from trial_stream(seed, i) only, counts are integers, and the paper rule
// decides on prefixes of the trial indices (an interrupted run excepted). Threads the system refuses
// to start are done without, when at least one started (ResourceError otherwise).
SimulationResult simulate(const Model& model, const SimulationOptions& options);
SimulationResult simulate(const CompiledModel& model, const SimulationOptions& options);

// The estimates and intervals of a run from its counts (what simulate() ends with; `mrsc merge` too).
// Sets every field but threads, seconds, tiny_probability and the interruption.
SimulationResult summarize(const TrialCounts& counts, int robots, const SimulationOptions& options);

}  // namespace mrsc::mc
