// The one place that chooses a synthesis method: checks the options, builds the evaluator for the
// objective, and calls the method's file (one per method, docs/synthesis.md).
#include "mrsc/synth/Synthesize.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/synth/DActISNoComm.hpp"
#include "mrsc/synth/DActNoISComm.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/PActGenetic.hpp"
#include "mrsc/synth/PActGradient.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <utility>

namespace mrsc::synth {

std::string_view method_name(Method m) {
  switch (m) {
    case Method::DActNoISNoComm: return "dact-nois-nocomm";
    case Method::DActISNoComm: return "dact-is-nocomm";
    case Method::DActNoISComm: return "dact-nois-comm";
    case Method::PActNoISNoComm: return "pact-nois-nocomm";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : {Method::DActNoISNoComm, Method::DActISNoComm, Method::DActNoISComm, Method::PActNoISNoComm})
    if (method_name(m) == name) return m;
  return std::nullopt;
}

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw InputError(message);
}
bool probability(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }
bool percent(double x) { return std::isfinite(x) && x >= 0.0 && x <= 100.0; }
}  // namespace

void validate(const SynthOptions& o) {
  const bool pact = o.method == Method::PActNoISNoComm;
  if (o.baseline.alpha) require(probability(*o.baseline.alpha), "--alpha must be a probability in [0, 1]");
  if (o.noise_floor) require(probability(*o.noise_floor) && *o.noise_floor < 1.0, "--noise-floor must be auto or a number in [0, 1)");
  require(o.internal_state.max_candidates >= 1 && o.communication.max_candidates >= 1, "--max-candidates must be at least 1");
  require(o.internal_state.max_istates >= 1 && o.internal_state.max_istates <= 100000, "--max-istates must be between 1 and 100000");
  require(o.internal_state.max_paths >= 1, "--max-paths must be at least 1");
  require(o.internal_state.max_passes >= 1 && o.internal_state.max_passes <= 100, "--max-passes must be between 1 and 100");
  require(std::isfinite(o.communication.coloring_time_limit) && o.communication.coloring_time_limit >= 0,
          "--coloring-time-limit must be a number of seconds >= 0");
  require(o.evaluator.trials >= 1 && o.evaluator.trials <= 1'000'000'000, "--trials must be between 1 and 1000000000");
  require(o.evaluator.max_states >= 1, "--max-states must be at least 1");
  require(o.digits >= 1 && o.digits <= 6, "--digits must be between 1 and 6");
  const GeneticOptions& g = o.genetic;
  require(g.population >= 1 && g.population <= 100000, "--population must be between 1 and 100000");
  require(g.generations >= 0 && g.generations <= 100000, "--generations must be between 0 and 100000");
  require(percent(g.elite) && percent(g.mutation) && percent(g.crossover), "--elite, --mutation and --crossover are percentages in [0, 100]");
  if (pact && o.optimizer == Optimizer::Genetic) (void)generation_plan(g);  // throws when the percentages do not fit
  const GradientOptimizerOptions& d = o.gradient;
  require(d.starts >= 1 && d.starts <= 10000, "--starts must be between 1 and 10000");
  require(d.max_evaluations >= 1 && d.max_evaluations <= 1'000'000, "--max-evaluations must be between 1 and 1000000");
  if (d.lower) require(probability(*d.lower) && *d.lower < 1.0, "--lower must be in [0, 1)");
  const Objective& obj = o.objective;
  const bool default_objective = obj.kind == Objective::Kind::Success && !obj.max_expected_rounds;
  require(pact || default_objective, "--objective, --horizon and --max-expected-rounds apply to --method pact-nois-nocomm only");
  if (obj.kind == Objective::Kind::Within) require(obj.horizon >= 1 && obj.horizon <= 100'000'000, "--objective within needs --horizon K, 1 <= K <= 100000000");
  if (obj.max_expected_rounds) require(std::isfinite(*obj.max_expected_rounds) && *obj.max_expected_rounds > 0, "--max-expected-rounds must be a positive number");
  if (pact && o.optimizer == Optimizer::Gradient)
    require(o.evaluator.kind == EvaluatorKind::Exact, "--optimizer gradient needs --evaluator exact (the gradient comes from the exact chain)");
}

std::vector<double> noise_floor_candidates(const Model& model) {
  std::vector<double> floors{0.0};
  for (const auto& obs : model.world.O.by_state)
    for (const auto& w : obs)
      if (!w.p.is_zero() && w.p.value() > 0.0 && w.p.value() < 1.0) floors.push_back(w.p.value());
  std::sort(floors.begin(), floors.end());
  floors.erase(std::unique(floors.begin(), floors.end()), floors.end());
  return floors;
}

namespace {

SynthesisResult run_method(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  switch (options.method) {
    case Method::DActNoISNoComm: return synthesize_dact_nois_nocomm(model, options);
    case Method::DActISNoComm: return synthesize_dact_is_nocomm(model, options, evaluator);
    case Method::DActNoISComm: return synthesize_dact_nois_comm(model, options, evaluator);
    case Method::PActNoISNoComm:
      return options.optimizer == Optimizer::Gradient ? synthesize_pact_gradient(model, options, evaluator)
                                                       : synthesize_pact_genetic(model, options, evaluator);
  }
  throw InputError("unknown synthesis method");
}

std::string floor_text(double f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", f);
  return buf;
}

// --noise-floor auto (docs/synthesis.md, "The noise floor"): the method once per candidate floor, with
// the one evaluator (so the stop, the progress and the best controller so far span all of them); the
// result with the highest P(success) by the evaluator is kept, ties (same_score) to the lower floor.
SynthesisResult choose_noise_floor(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  const auto t0 = std::chrono::steady_clock::now();
  const long evaluations0 = evaluator.evaluations();
  const double seconds0 = evaluator.seconds();
  const std::vector<double> floors = noise_floor_candidates(model);
  NoiseFloorChoice choice;
  choice.automatic = true;
  std::optional<SynthesisResult> best;
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < floors.size(); ++i) {
    poll(options.evaluator.stop, "synthesis");
    SynthOptions o = options;
    o.noise_floor = floors[i];
    // A floor whose controllers outgrow a guard (--max-states, the memory budget) is skipped and
    // reported: the others still answer. Only when every floor does is it the run's error.
    std::optional<SynthesisResult> run;
    try {
      run = run_method(model, o, evaluator);
    } catch (const LimitError& e) {
      if (i + 1 == floors.size() && !best) throw;
      NoiseFloorChoice::Tried t{floors[i], 0.0, 0, 0.0, false, e.what()};
      choice.tried.push_back(std::move(t));
      continue;
    }
    SynthesisResult& r = *run;
    const double p = r.evaluation ? r.evaluation->p_success : 0.0;
    choice.tried.push_back({floors[i], p, r.evaluations, r.seconds, false, {}});
    if (!best || (p > best->evaluation->p_success && !same_score(p, best->evaluation->p_success))) {
      best = std::move(r);
      best_index = i;
    }
  }
  choice.tried[best_index].chosen = true;
  choice.chosen = floors[best_index];

  Decision d;
  d.kind = "noise-floor";
  d.text = "Noise floor chosen by the evaluator (--noise-floor auto): the method ran with each of the " + std::to_string(floors.size()) +
           " candidate floors (0 and every distinct O(s, x) below 1 of the model; any other floor gives the result of the largest "
           "candidate below it) and the result with the highest P(success) is kept, ties to the lower floor: " +
           floor_text(choice.chosen) + ". The best among these results, not a global optimum of the controller.";
  d.score = "P(success)";
  for (const auto& t : choice.tried)
    d.candidates.push_back({"floor " + floor_text(t.floor) + (t.skipped.empty() ? "" : " (skipped: " + t.skipped + ")"), t.p_success, std::nullopt, t.chosen});
  best->decisions.push_back(std::move(d));
  best->noise_floor = std::move(choice);
  best->evaluations = evaluator.evaluations() - evaluations0;
  best->evaluation_seconds = evaluator.seconds() - seconds0;
  best->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(*best);
}

}  // namespace

SynthesisResult synthesize(const Model& model, const SynthOptions& options) {
  validate(options);
  // Figs. 4.4-4.7 pair each task edge with an (observation, action) whose P(s, a, s') moves the task
  // along it. A population world's edge is made by several robots' switches, none of which moves
  // the task by itself, so there is nothing to pair (docs/synthesis.md, "Population worlds").
  if (model.population)
    throw InputError(SourceLoc{model.file, 0, 0},
                     "mrsc synth's methods (Section 4.2) build rules from task edges that one action can take; in a population world "
                     "(world.kind: population) an edge needs several robots to switch, so they do not apply. Write the controller's rules "
                     "(examples/foraging shows three) and check them with mrsc analyze and mrsc curves.");
  EvaluatorOptions eo = options.evaluator;
  options.objective.configure(eo);
  Evaluator evaluator(eo);
  if (options.best_so_far)
    evaluator.track_best(options.best_so_far, [&options](const Evaluation& e) { return options.objective.fitness(e); },
                         options.method == Method::PActNoISNoComm ? options.objective.describe() : "P(success)");
  const bool uses_floor = options.method == Method::DActISNoComm || options.method == Method::DActNoISComm;
  if (uses_floor && !options.noise_floor) return choose_noise_floor(model, options, evaluator);
  SynthesisResult r = run_method(model, options, evaluator);
  if (uses_floor) r.noise_floor = NoiseFloorChoice{false, *options.noise_floor, {}};
  return r;
}

}  // namespace mrsc::synth
