// The probabilistic model the methods score candidates with (Section 4.1.2): the exact chain
// (verifier/analysis) or Monte Carlo (lib/montecarlo), counting the evaluations and their time.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/montecarlo/TrialCounts.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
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
  // --time-limit and SIGINT/SIGTERM: polled before and inside every evaluation (StoppedError), with
  // the evaluations and the best score so far as progress.
  const StopCondition* stop = nullptr;
  // mc: each evaluation's trials shared between processes (MPI ranks; cli/Distributed.hpp), or null.
  mc::TrialDistribution* distribution = nullptr;
};

// The best controller evaluated so far, kept where the caller can read it when the run is stopped
// before its end (synth -o then writes it).
struct BestSoFar {
  std::optional<Controller> controller;
  double score = 0.0;     // by the score the Evaluator was given (Objective::fitness)
  long evaluation = 0;    // which evaluation found it
  long evaluations = 0;   // evaluations so far, of all candidates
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
  // Models evaluated before (the same model text: world, robots and controller), answered from the
  // memo without a new evaluation: --noise-floor auto runs a method once per candidate floor, and
  // neighbouring floors propose many of the same controllers.
  long repeats() const { return repeats_; }
  double seconds() const { return seconds_; }
  std::string name() const;  // "exact" or "mc"
  std::string describe() const;  // "exact chain" / "Monte Carlo, 10000 trials, seed 1"

  // Counts work done outside evaluate() (the gradient optimizer's value-and-gradient solves), and
  // polls the stop like evaluate().
  void account(long evaluations, double seconds);

  // Keeps in *best the controller of every evaluated model that beats it by `score`; offer() is for
  // models evaluated outside evaluate() (the gradient optimizer's points).
  void track_best(BestSoFar* best, std::function<double(const Evaluation&)> score, std::string score_name);
  void offer(const Model& model, double score);

private:
  void progress();

  EvaluatorOptions options_;
  long evaluations_ = 0;
  long repeats_ = 0;
  double seconds_ = 0.0;
  std::unordered_map<std::string, Evaluation> memo_;  // by write_model_yaml of the model evaluated
  BestSoFar* best_ = nullptr;
  std::function<double(const Evaluation&)> score_;
  std::string score_name_ = "score";
};

// Two scores are the same when they differ by at most this relative amount: ties are then broken by
// a documented order, never by rounding noise.
bool same_score(double a, double b);

}  // namespace mrsc::synth
