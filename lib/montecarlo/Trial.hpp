// One Monte Carlo trial of the round semantics (docs/semantics.md; the inner loop of the
// dissertation's Fig. 4.2): from the start state until success, failure or the --max-rounds cut.
#pragma once

#include "mrsc/montecarlo/ActTables.hpp"
#include "mrsc/montecarlo/CompiledModel.hpp"
#include "mrsc/montecarlo/Random.hpp"
#include "mrsc/montecarlo/TrialCounts.hpp"
#include "mrsc/util/FlatKeyMap.hpp"

#include <atomic>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace mrsc::mc {

enum class TrialOutcome { Success, Failure, Timeout };
std::string_view outcome_name(TrialOutcome outcome);  // "success", "failure", "timeout"

// Runs trials one after another with buffers sized once for the model: no heap allocation inside a
// trial. One runner per thread; the CompiledModel must outlive it.
class TrialRunner {
public:
  struct Summary {
    TrialOutcome outcome = TrialOutcome::Timeout;
    int rounds = 0;          // rounds started, including the last; max_rounds for a timeout
    StateId terminal = -1;   // the terminal state of a success
    bool stuck = false;      // a timeout decided early: the trial sat in a dead state (CompiledModel::dead)
    int rounds_simulated = 0;  // rounds actually run (fewer than max_rounds when stuck)
  };

  explicit TrialRunner(const CompiledModel& model);

  // Trial number `trial` of a run with `seed`: its random stream depends on these two only.
  // A trial in a dead state is cut at once; its outcome (a timeout) and reached states are exactly
  // those of running it to max_rounds, so this changes no result, only the time taken.
  Summary run(std::uint64_t seed, std::uint64_t trial, int max_rounds) { return run(seed, trial, max_rounds, nullptr, false); }

  // The task states reached by the last run, in the order first reached (start first).
  const std::vector<StateId>& reached() const { return reached_; }

  // Where the roles matter (a population world): called after every round of run() with the round
  // number and the robots per role at its end; the trial's task verdict does not stop it when
  // `free_run` is set (the robots keep working for curves of the allocation over time, while the
  // Summary still reports the task's outcome and when it happened).
  struct RoundObserver {
    virtual ~RoundObserver() = default;
    virtual void after_round(int round, StateId task, const std::vector<std::uint32_t>& roles) = 0;
  };
  Summary run(std::uint64_t seed, std::uint64_t trial, int max_rounds, RoundObserver* observer, bool free_run);

  // Trials [first, last) of a run with `seed`, each added to `counts` (sized for the model) exactly
  // as run() followed by add_trial() would add it; checks `stop` before each trial and returns the
  // number run. reached() is not kept. One call per block of trials keeps the per-trial work (no call, no list of reached
  // states to walk and clear) small where trials are short.
  std::uint64_t run_block(std::uint64_t seed, std::uint64_t first, std::uint64_t last, int max_rounds, TrialCounts& counts,
                          const std::atomic<bool>* stop = nullptr);

private:
  void reach(StateId s);
  void new_trial();
  void use_seed(std::uint64_t seed);
  // The folded trials [first, last) (CompiledModel::folded, start state not terminal): into `counts`
  // when Count, else the one trial's Summary into *summary and its reached states into reached().
  template <bool Waits, bool Count>
  std::uint64_t run_folded(std::uint64_t first, std::uint64_t last, int max_rounds, TrialCounts* counts, Summary* summary,
                           const std::atomic<bool>* stop);
  Summary run_population(std::uint64_t seed, std::uint64_t trial, int max_rounds, RoundObserver* observer, bool free_run);
  // The alias cells of O for a robot of role `own` with the current role counts: [first, count).
  std::pair<std::uint32_t, std::uint32_t> observation_table(StateId s, RoleId own);

  const CompiledModel* model_;
  std::vector<std::int32_t> istate_;  // m_r
  std::vector<std::int32_t> obs_;     // x_r, kept between the passes when messages matter
  std::vector<std::int32_t> acts_;    // the actions of this round's acting robots
  std::vector<std::int32_t> waiting_;  // folded rounds: the deferred contexts of the robots whose step 4 needs Cr
  ActTables act_tables_;
  std::uint64_t seed_ = 0, seed_word_ = 0;  // the seed's half of trial_stream, computed once per seed
  // A state's mark equals mark_ once the current trial has reached it: a new trial is a new mark,
  // not a pass over the states.
  std::vector<std::uint32_t> reached_mark_;
  std::uint32_t mark_ = 0;
  std::vector<StateId> reached_;
  // Population worlds: every robot's role, the counts, and O's alias tables per configuration met
  // (a cache of this runner's own: the contents depend on the model only, so results do not).
  std::vector<std::int32_t> role_;
  std::vector<std::uint32_t> role_counts_;
  std::vector<std::int32_t> actor_;  // the robot of each acting slot
  std::vector<CompiledModel::AliasCell> cells_;
  FlatKeyMap<std::uint64_t> tables_;  // [s, own, counts...] -> (first << 32 | count) + 1
  std::vector<std::uint32_t> key_;
  std::vector<ObservationChance<double>> chances_;
  std::vector<ActionOutcome<double>> outcomes_;
};

// One finished trial of `runner` (its Summary and reached()) into the counts.
void add_trial(TrialCounts& counts, const TrialRunner::Summary& s, const std::vector<StateId>& reached);

// A single trial with everything a test wants to look at.
struct TrialRecord {
  TrialOutcome outcome = TrialOutcome::Timeout;
  int rounds = 0;
  std::optional<StateId> terminal;
  std::vector<StateId> reached;  // in the order first reached
  bool stuck = false;
};

TrialRecord run_trial(const CompiledModel& model, std::uint64_t seed, std::uint64_t trial, int max_rounds);
TrialRecord run_trial(const Model& model, std::uint64_t seed, std::uint64_t trial, int max_rounds);

}  // namespace mrsc::mc
