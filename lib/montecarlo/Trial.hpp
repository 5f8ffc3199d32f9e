// One Monte Carlo trial of the round semantics (docs/semantics.md; the inner loop of the
// dissertation's Fig. 4.2): from the start state until success, failure or the --max-rounds cut.
#pragma once

#include "montecarlo/CompiledModel.hpp"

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
  Summary run(std::uint64_t seed, std::uint64_t trial, int max_rounds);

  // The task states reached by the last run, in the order first reached (start first).
  const std::vector<StateId>& reached() const { return reached_; }

private:
  void reach(StateId s);

  const CompiledModel* model_;
  std::vector<std::int32_t> istate_;  // m_r
  std::vector<std::int32_t> obs_;     // x_r, kept between the passes when messages matter
  std::vector<std::int32_t> acts_;    // the actions of this round's acting robots
  std::vector<char> reached_flag_;
  std::vector<StateId> reached_;
};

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
