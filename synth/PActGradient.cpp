// Gradient synthesis of PAct-NoIS-NoComm controllers: success_gradient() gives the objective and its
// exact gradient in one forward and one adjoint solve; NLopt moves theta in [lower, 1]^d from several
// starts (the baseline, then random points); the best point is rounded to --digits and re-evaluated.
#include "mrsc/synth/PActGradient.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/synth/ControllerDraft.hpp"
#include "mrsc/synth/RunMeter.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/Random.hpp"
#include "mrsc/verifier/analysis/Gradient.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

namespace mrsc::synth {
namespace {


Model model_at(const Model& model, const std::vector<ActRule>& rules, const std::vector<double>& theta) {
  ControllerDraft d = act_only_draft(rules);
  for (std::size_t i = 0; i < rules.size(); ++i) d.act[i].p = exact_probability(theta[i]);
  return with_controller(model, d);
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    default: return "code " + std::to_string(static_cast<int>(r));
  }
}

// The state one optimizer run shares with its callbacks.
struct Run {
  const Model* model = nullptr;
  const std::vector<ActRule>* rules = nullptr;
  const Objective* objective = nullptr;
  std::uint64_t max_states = 0;
  Evaluator* evaluator = nullptr;
  long evaluations = 0;
  // The last point evaluated, shared by the objective and the constraint (NLopt asks for both at x).
  std::vector<double> last_x;
  GradientPoint last;
  // The best point seen by Deb's rule (feasible beats infeasible; then the objective).
  std::vector<double> best_x;
  double best_fitness = -1e300;
  std::exception_ptr error;

  const GradientPoint& at(const std::vector<double>& x) {
    if (x == last_x && evaluations > 0) return last;
    const auto t0 = std::chrono::steady_clock::now();
    last = gradient_point(*model, *rules, x, *objective, max_states, evaluator->options().stop);
    ++evaluations;
    last_x = x;
    const double fit = last.constraint > 0 ? -last.constraint : last.objective;
    if (fit > best_fitness) {
      best_fitness = fit;
      best_x = x;
      evaluator->offer(model_at(*model, *rules, x), fit);
    }
    evaluator->account(1, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return last;
  }
};

double objective_cb(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  try {
    const GradientPoint& p = run.at(x);
    if (!grad.empty()) grad = p.d_log;
    return p.log_objective;
  } catch (...) {
    run.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

double constraint_cb(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  try {
    const GradientPoint& p = run.at(x);
    if (!grad.empty()) grad = p.d_constraint;
    return p.constraint;
  } catch (...) {
    run.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

GradientPoint gradient_point(const Model& model, const std::vector<ActRule>& rules, const std::vector<double>& theta,
                             const Objective& objective, std::uint64_t max_states, const StopCondition* stop) {
  std::vector<RuleRef> params;
  for (std::size_t i = 0; i < rules.size(); ++i) params.push_back({RuleRef::Kind::Act, static_cast<int>(i)});
  GradientOptions go;
  go.build.max_states = max_states;
  go.build.stop = stop;
  go.solver.stop = stop;
  if (objective.kind == Objective::Kind::Within) go.horizon = objective.horizon;
  const GradientResult r = success_gradient(model_at(model, rules, theta), params, go);
  GradientPoint p;
  const std::size_t n = rules.size();
  if (objective.kind == Objective::Kind::Within) {
    p.objective = r.p_within.value_or(0.0);
    p.d_objective = r.d_within;
  } else {
    p.objective = r.p_success;
    p.d_objective = r.d_success;
  }
  p.d_objective.resize(n, 0.0);
  if (p.objective > 0) {
    p.log_objective = std::log(p.objective);
    for (double d : p.d_objective) p.d_log.push_back(d / p.objective);
  } else {
    p.log_objective = kDeadLog;
    p.d_log.assign(n, 0.0);
  }
  p.expected_rounds = r.expected_rounds;
  p.d_constraint.assign(n, 0.0);
  if (objective.max_expected_rounds) {
    const double t = *objective.max_expected_rounds;
    if (r.expected_rounds) {
      p.constraint = (*r.expected_rounds - t) / t;
      for (std::size_t i = 0; i < n && i < r.d_expected_rounds.size(); ++i) p.d_constraint[i] = r.d_expected_rounds[i] / t;
    } else {
      p.constraint = Objective::kInfeasible;
    }
  }
  return p;
}

SynthesisResult synthesize_pact_gradient(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  const RunMeter meter(evaluator);
  if (evaluator.options().kind != EvaluatorKind::Exact)
    throw InputError("--optimizer gradient needs the exact evaluator (--evaluator exact): the gradient comes from the chain");
  SynthesisResult out;
  out.method = Method::PActNoISNoComm;
  const std::vector<ActRule> base = baseline_rules(model, options.baseline, &out.decisions);
  if (base.empty()) throw InputError("the baseline (Fig. 4.4) has no Act rule: there is nothing to optimise");
  const std::size_t n = base.size();
  const GradientOptimizerOptions& go = options.gradient;
  const bool constrained = options.objective.max_expected_rounds.has_value();
  const nlopt::algorithm alg = constrained || go.algorithm == GradientAlgorithm::Mma ? nlopt::LD_MMA : nlopt::LD_LBFGS;
  const std::string alg_name = alg == nlopt::LD_MMA ? "MMA" : "L-BFGS";
  const double lower = go.lower ? *go.lower : std::pow(10.0, -options.digits);

  Rng rng(options.seed);
  std::vector<std::vector<double>> starts;
  starts.push_back(std::vector<double>(n, 1.0));
  for (int s = 1; s < go.starts; ++s) {
    std::vector<double> x(n);
    for (auto& v : x) v = lower + (1.0 - lower) * (1.0 - rng.uniform01());  // (lower, 1]
    starts.push_back(x);
  }
  out.decisions.push_back({"population",
                           "Maximise log " + options.objective.describe() + " over the " + std::to_string(n) +
                               " baseline Act rule probabilities in [" + num(lower) + ", 1] with NLopt " + alg_name +
                               " on the exact gradient (one forward and one adjoint solve per evaluation), from " +
                               std::to_string(starts.size()) + " start" + (starts.size() == 1 ? "" : "s") +
                               ": the baseline (all 1) and random points; at most " + std::to_string(go.max_evaluations) +
                               " evaluations each.",
                           {}, "", {}});

  std::vector<double> best_x;
  double best_fitness = -1e300;
  Decision starts_log;
  starts_log.kind = "start";
  starts_log.score = "fitness: " + options.objective.describe() + " (negative: constraint violation)";
  for (std::size_t s = 0; s < starts.size(); ++s) {
    Run run;
    run.model = &model;
    run.rules = &base;
    run.objective = &options.objective;
    run.max_states = evaluator.options().max_states;
    run.evaluator = &evaluator;
    nlopt::opt opt(alg, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, lower));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_max_objective(objective_cb, &run);
    if (constrained) opt.add_inequality_constraint(constraint_cb, &run, 1e-9);
    opt.set_xtol_rel(1e-7);
    opt.set_ftol_rel(1e-12);
    opt.set_maxeval(go.max_evaluations);
    std::vector<double> x = starts[s];
    double f = 0;
    std::string how;
    try {
      how = result_name(opt.optimize(x, f));
    } catch (const nlopt::forced_stop&) {
      if (run.error) std::rethrow_exception(run.error);
      how = "forced stop";
    } catch (const nlopt::roundoff_limited&) {
      how = "stopped by round-off";
    } catch (const std::runtime_error& e) {
      if (run.error) std::rethrow_exception(run.error);
      how = std::string("stopped: ") + e.what();
    }
    if (run.best_x.empty()) continue;
    std::string xs;
    for (std::size_t i = 0; i < n; ++i) xs += (i ? ", " : "") + num(run.best_x[i]);
    starts_log.candidates.push_back({"start " + std::to_string(s + 1) + (s == 0 ? " (baseline)" : " (random)") + ": " +
                                         std::to_string(run.evaluations) + " evaluations, " + how + ", best at (" + xs + ")",
                                     run.best_fitness, std::nullopt, false});
    if (run.best_fitness > best_fitness && !same_score(run.best_fitness, best_fitness)) {
      best_fitness = run.best_fitness;
      best_x = run.best_x;
    }
  }
  if (best_x.empty()) throw AnalysisError("the gradient optimizer evaluated no point");
  for (auto& c : starts_log.candidates) c.chosen = same_score(c.score, best_fitness);
  for (auto& c : starts_log.candidates)
    if (c.chosen) {
      for (auto& other : starts_log.candidates)
        if (&other != &c) other.chosen = false;
      break;
    }
  starts_log.text = "Best over the starts: fitness " + num(best_fitness) + ".";
  out.decisions.push_back(starts_log);

  // The written controller has exact decimals: round to the nearest, keeping positive probabilities
  // positive; if that breaks the E[rounds] constraint, round up instead (faster robots) when that is better.
  auto rounded_model = [&](bool up, int* zeros) {
    ControllerDraft d = act_only_draft(base);
    *zeros = 0;
    for (std::size_t i = 0; i < n; ++i) {
      d.act[i].p = decimal_probability(best_x[i], options.digits, true, up);
      *zeros += d.act[i].p.is_zero() ? 1 : 0;
    }
    return with_controller(model, d);
  };
  int zeros = 0;
  out.model = rounded_model(false, &zeros);
  out.evaluation = evaluator.evaluate(out.model);
  double rounded = options.objective.fitness(*out.evaluation);
  std::string how = "to the nearest";
  if (constrained && options.objective.violation(*out.evaluation) > 0) {
    int zeros_up = 0;
    Model up = rounded_model(true, &zeros_up);
    const Evaluation e = evaluator.evaluate(up);
    if (options.objective.fitness(e) > rounded) {
      out.model = std::move(up);
      out.evaluation = e;
      rounded = options.objective.fitness(e);
      zeros = zeros_up;
      how = "up (rounding to the nearest broke the E[rounds] constraint)";
    }
  }
  out.decisions.push_back({"rounding",
                           "Rounded " + how + " to " + std::to_string(options.digits) + " decimals (a positive probability stays at least 10^-" +
                               std::to_string(options.digits) + "): fitness " + num(best_fitness) + " before, " + num(rounded) + " after" +
                               (zeros ? "; " + std::to_string(zeros) + " rule" + (zeros == 1 ? " is" : "s are") +
                                            " kept with p = 0 (the optimizer switched them off)"
                                      : std::string()) +
                               ".",
                           {}, "", {}});
  out.evaluator = evaluator.describe() + " with exact gradients";
  meter.stop(out, evaluator);
  return out;
}

}  // namespace mrsc::synth
