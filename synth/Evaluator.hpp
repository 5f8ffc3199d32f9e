// The probabilistic model the methods score candidates with (Section 4.1.2): the exact chain
// (verifier/analysis) or Monte Carlo (lib/montecarlo), counting the evaluations and their time.
#pragma once

#include "model/Model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrsc::synth {

enum class EvaluatorKind { Exact, MonteCarlo };

struct EvaluatorOptions {
  EvaluatorKind kind = EvaluatorKind::Exact;
  std::uint64_t max_states = 10'000'000;  // exact: --max-states of the chain build
  std::uint64_t trials = 10000;           // mc: trials per evaluation
  std::uint64_t seed = 1;                 // mc: the same seed for every evaluation (common random numbers)
  int threads = 0;                        // mc: 0 = every hardware thread
  std::optional<long> horizon;            // also P(success within K rounds); mc runs K rounds at most
};

// One evaluation of a model with a controller (model.robots robots).
struct Evaluation {
  double p_success = 0.0, p_failure = 0.0, p_stuck = 0.0;  // mc: p_stuck is the fraction of timeouts
  std::vector<double> reach;                                // by StateId: P(the task reaches it)
  std::optional<double> expected_rounds;                    // absent when infinite (or mc timeouts)
  std::optional<double> p_within;                           // with a horizon
  int states = 0;                                           // exact: chain states
};

class Evaluator {
public:
  explicit Evaluator(EvaluatorOptions options);

  // Throws what analyze()/simulate() throw (LimitError past max_states, AnalysisError).
  Evaluation evaluate(const Model& model);

  const EvaluatorOptions& options() const { return options_; }
  long evaluations() const { return evaluations_; }
  double seconds() const { return seconds_; }
  std::string name() const;  // "exact" or "mc"
  std::string describe() const;  // "exact chain" / "Monte Carlo, 10000 trials, seed 1"

  // Counts work done outside evaluate() (the gradient optimizer's value-and-gradient solves).
  void account(long evaluations, double seconds) {
    evaluations_ += evaluations;
    seconds_ += seconds;
  }

private:
  EvaluatorOptions options_;
  long evaluations_ = 0;
  double seconds_ = 0.0;
};

// Two scores are the same when they differ by at most this relative amount: ties are then broken by
// a documented order, never by rounding noise.
bool same_score(double a, double b);

}  // namespace mrsc::synth
