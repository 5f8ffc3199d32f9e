// Scores a candidate controller: analyze() on the exact chain, or simulate() with a fixed seed (the
// same for every candidate, so that Monte Carlo comparisons use common random numbers).
#include "mrsc/synth/Evaluator.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mrsc::synth {

Evaluator::Evaluator(EvaluatorOptions options) : options_(options) {}

std::string Evaluator::name() const { return options_.kind == EvaluatorKind::Exact ? "exact" : "mc"; }

std::string Evaluator::describe() const {
  if (options_.kind == EvaluatorKind::Exact) return "exact chain";
  return "Monte Carlo, " + std::to_string(options_.trials) + " trials, seed " + std::to_string(options_.seed);
}

void Evaluator::track_best(BestSoFar* best, std::function<double(const Evaluation&)> score, std::string score_name) {
  best_ = best;
  score_ = std::move(score);
  score_name_ = std::move(score_name);
}

void Evaluator::offer(const Model& model, double score) {
  if (!best_ || !model.controller || (best_->controller && !(score > best_->score))) return;
  best_->controller = *model.controller;
  best_->score = score;
  best_->evaluation = evaluations_;
}

void Evaluator::progress() {
  if (best_) best_->evaluations = evaluations_;
  if (!options_.stop) return;
  Progress p{"synthesis", "evaluations", static_cast<std::uint64_t>(evaluations_)};
  if (best_ && best_->controller) {
    p.best = best_->score;
    p.best_name = score_name_;
  }
  options_.stop->report(p);
}

void Evaluator::account(long evaluations, double seconds) {
  evaluations_ += evaluations;
  seconds_ += seconds;
  progress();
}

Evaluation Evaluator::evaluate(const Model& model) {
  poll(options_.stop, "synthesis");
  // The whole model's text is the key, so only an identical model is answered from the memo (exact
  // and Monte Carlo alike: the Monte Carlo evaluation is a function of the model and the fixed seed).
  std::string key = write_model_yaml(model);
  if (auto it = memo_.find(key); it != memo_.end()) {
    ++repeats_;
    progress();
    return it->second;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation e;
  if (options_.kind == EvaluatorKind::Exact) {
    AnalysisOptions a;
    a.build.max_states = options_.max_states;
    a.build.stop = options_.stop;
    a.solver.stop = options_.stop;
    a.horizon = options_.horizon;
    AnalysisResult r = analyze(model, a);
    e.p_success = r.p_success.value;
    e.p_failure = r.p_failure.value;
    e.p_stuck = r.p_stuck.value;
    for (const Number& n : r.reach) e.reach.push_back(n.value);
    if (r.expected_rounds) e.expected_rounds = r.expected_rounds->value;
    if (r.horizon) e.p_within = r.horizon->p_success.value;
    e.states = r.states;
  } else {
    mc::SimulationOptions s;
    s.stop = mc::StopRule::Trials;
    s.trials = options_.trials;
    s.seed = options_.seed;
    s.threads = options_.threads;
    if (options_.horizon) s.max_rounds = static_cast<int>(std::clamp<long>(*options_.horizon, 1, mc::kMaxMaxRounds));
    s.stop_condition = options_.stop;
    s.distribution = options_.distribution;
    mc::validate(s);
    mc::SimulationResult r = mc::simulate(model, s);
    // A stopped run is a partial estimate: no score for a candidate.
    if (r.interrupted) {
      poll(options_.stop, "synthesis (a Monte Carlo evaluation)");
      // Stopped on another MPI rank only (the flags are combined with the counts): every rank stops
      // at this same evaluation, so that they stay in step.
      throw StoppedError(r.interrupted_by_signal ? StoppedError::Why::Signal : StoppedError::Why::TimeLimit,
                         "synthesis (a Monte Carlo evaluation) was stopped on another MPI rank: " + r.stopped_by);
    }
    const double n = static_cast<double>(r.trials);
    e.p_success = static_cast<double>(r.successes) / n;
    e.p_failure = static_cast<double>(r.failures) / n;
    e.p_stuck = static_cast<double>(r.timeouts) / n;
    for (StateId st = 0; st < model.state_count(); ++st) e.reach.push_back(r.reach_fraction(st));
    if (r.timeouts == 0 && r.rounds.count > 0) e.expected_rounds = r.rounds.mean;
    if (options_.horizon) e.p_within = e.p_success;  // trials are cut after K rounds
  }
  ++evaluations_;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  memo_.emplace(std::move(key), e);
  if (score_) offer(model, score_(e));
  progress();
  return e;
}

bool same_score(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1e-300, std::fabs(a), std::fabs(b)}); }

}  // namespace mrsc::synth
