// `mrsc synth MODEL --method M`: the facade's synthesis (api/Synthesize.hpp) with -o, the controller in
// the notation of Tables 5.1-5.4, decisions, analysis and findings. Exit 1 with an error-level finding.
#include "Commands.hpp"
#include "Distributed.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/api/Synthesize.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/Observability.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

namespace mrsc::cli {
namespace {

struct SynthArgs {
  std::string model, method, out;
  std::optional<long long> robots;
  std::string evaluator = "exact";
  bool json = false;
  std::optional<double> alpha;
  std::string noise_floor = "auto";
  std::string message_set = "relative", coloring = "greedy";
  double coloring_time_limit = 10.0;
  int max_candidates = 8, max_istates = 64, max_passes = 4;
  long long max_paths = 1000;
  std::string optimizer = "ga", algorithm = "lbfgs";
  int population = 20, generations = 30, starts = 5, max_evaluations = 500, digits = 4;
  double elite = 20, mutation = 40, crossover = 40;
  std::optional<double> lower;
  bool no_seed_baseline = false, always_resolve = false, refine = false;
  long long seed = 1;
  std::string objective = "success";
  std::optional<long long> horizon;
  std::optional<double> max_expected_rounds;
  long long trials = 10000, max_states = 10'000'000;
  std::uint64_t seed_value() const { return static_cast<std::uint64_t>(seed); }
  int threads = 0;
  std::string given;  // the options given on the command line, for the -o header
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

constexpr long long kIntMax = std::numeric_limits<int>::max();

std::string short_num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

template <class T>
T pick(const std::string& option, const std::string& value, std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  for (const auto& [name, v] : choices) {
    if (value == name) return v;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw InputError(option + " must be one of " + names + ", got '" + value + "'");
}

// --noise-floor auto (the default: chosen among the candidates by the evaluator) or a number in [0, 1).
std::optional<double> parse_noise_floor(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::string message = "--noise-floor must be auto or a number in [0, 1), got '" + text + "'";
  std::size_t used = 0;
  double f = 0.0;
  try {
    f = std::stod(text, &used);
  } catch (const std::exception&) {
    throw InputError(message);
  }
  if (used != text.size() || !std::isfinite(f) || f < 0.0 || f >= 1.0) throw InputError(message);
  return f;
}

synth::SynthOptions options_of(const SynthArgs& a) {
  using namespace synth;
  SynthOptions o;
  const auto m = parse_method(a.method);
  if (!m) throw InputError("--method must be one of dact-nois-nocomm, dact-is-nocomm, dact-nois-comm, pact-nois-nocomm, got '" + a.method + "'");
  o.method = *m;
  o.evaluator.kind = pick<EvaluatorKind>("--evaluator", a.evaluator, {{"exact", EvaluatorKind::Exact}, {"mc", EvaluatorKind::MonteCarlo}});
  if (a.trials < 1) throw InputError("--trials must be at least 1");
  if (a.max_states < 1) throw InputError("--max-states must be at least 1");
  if (a.threads < 0) throw InputError("--threads must be 0 (all) or more");
  if (a.max_paths < 1) throw InputError("--max-paths must be at least 1");
  o.evaluator.trials = static_cast<std::uint64_t>(a.trials);
  o.evaluator.max_states = static_cast<std::uint64_t>(a.max_states);
  o.evaluator.seed = a.seed_value();
  o.evaluator.threads = a.threads;
  o.noise_floor = parse_noise_floor(a.noise_floor);
  o.baseline.alpha = a.alpha;
  o.internal_state.max_candidates = a.max_candidates;
  o.internal_state.max_istates = a.max_istates;
  o.internal_state.max_paths = static_cast<std::size_t>(a.max_paths);
  o.internal_state.max_passes = a.max_passes;
  o.internal_state.always_resolve = a.always_resolve;
  o.internal_state.refine = a.refine;
  o.communication.max_candidates = a.max_candidates;
  o.communication.message_set = pick<MessageSet>("--message-set", a.message_set, {{"relative", MessageSet::Relative}, {"unique", MessageSet::Unique}});
  o.communication.coloring = pick<ColoringKind>("--coloring", a.coloring, {{"greedy", ColoringKind::Greedy}, {"exact", ColoringKind::Exact}});
  o.communication.coloring_time_limit = a.coloring_time_limit;
  o.optimizer = pick<Optimizer>("--optimizer", a.optimizer, {{"ga", Optimizer::Genetic}, {"gradient", Optimizer::Gradient}});
  o.genetic.population = a.population;
  o.genetic.generations = a.generations;
  o.genetic.elite = a.elite;
  o.genetic.mutation = a.mutation;
  o.genetic.crossover = a.crossover;
  o.genetic.seed_baseline = !a.no_seed_baseline;
  o.gradient.algorithm = pick<GradientAlgorithm>("--algorithm", a.algorithm, {{"lbfgs", GradientAlgorithm::Lbfgs}, {"mma", GradientAlgorithm::Mma}});
  o.gradient.starts = a.starts;
  o.gradient.max_evaluations = a.max_evaluations;
  o.gradient.lower = a.lower;
  o.seed = a.seed_value();
  o.digits = a.digits;
  o.objective.kind = pick<Objective::Kind>("--objective", a.objective, {{"success", Objective::Kind::Success}, {"within", Objective::Kind::Within}});
  if (o.objective.kind == Objective::Kind::Within) {
    if (!a.horizon) throw InputError("--objective within needs --horizon K");
    o.objective.horizon = static_cast<long>(*a.horizon);
  } else if (a.horizon) {
    throw InputError("--horizon applies to --objective within only");
  }
  o.objective.max_expected_rounds = a.max_expected_rounds;
  return o;
}

void print_finding_line(const Finding& f) {
  std::cout << "  " << severity_name(f.severity) << " [" << f.code << "] " << f.message << "\n";
}

// The model with `controller` in place of whatever the input had, as a file, written whole (-o).
void write_output(const std::string& path, const std::string& text) {
  OutputFile f(path);
  f.write(text);
  f.commit();
}

// "noise floor: auto, chose 0.0575 (P(success) 0.0158; best of 27 candidates, the [noise-floor] decision lists them)"
std::string noise_floor_line(const synth::SynthesisResult& r) {
  const synth::NoiseFloorChoice& c = *r.noise_floor;
  if (!c.automatic) return "noise floor: " + short_num(c.chosen) + " (given)";
  double p = 0.0;
  std::size_t skipped = 0;
  for (const auto& t : c.tried) {
    if (t.chosen) p = t.p_success;
    skipped += t.skipped.empty() ? 0 : 1;
  }
  const std::string guard = skipped == 0 ? "" : ", " + std::to_string(skipped) + " of them skipped by a guard such as --max-states";
  return "noise floor: auto, chose " + short_num(c.chosen) + " (P(success) " + short_num(p) + " by the evaluator, the best of " +
         std::to_string(c.tried.size()) + " candidate floors" + guard + "; the [noise-floor] decision lists them)";
}

int run_synth(const SynthArgs& a) {
  synth::SynthOptions opts = options_of(a);
  RunContext ctx(*a.run, "synth", a.json);
  LoadedModel input = load_model(a.model, a.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters());
  const int file_robots = input.model.robots;  // the facade applies --robots; the file keeps these
  opts.evaluator.stop = ctx.stop();
  // Under mpirun the ranks share each Monte Carlo evaluation's trials and run the same synthesis in
  // step (every evaluation gives every rank the same numbers); rank 0 prints and writes -o.
  dist::JobDistribution job;
  if (dist::size() > 1) {
    if (opts.evaluator.kind != synth::EvaluatorKind::MonteCarlo)
      throw InputError("mrsc synth shares only Monte Carlo evaluations between MPI processes: give --evaluator mc, or run "
                       "it without mpirun (the exact evaluator would do the same work on every rank)");
    opts.evaluator.distribution = &job;
  }
  synth::BestSoFar best;
  opts.best_so_far = &best;
  // The synthesis, its analysis and checks are the facade's (api/Synthesize.hpp); this prints the report.
  SynthesizeRequest request;
  request.robots = a.robots;
  request.method = a.method;
  request.options = opts;
  request.command = "mrsc synth " + a.model + a.given;
  request.output = a.out;
  if (!a.out.empty() && dist::root()) request.write = [&a](const std::string& text) { write_output(a.out, text); };
  request.stop = ctx.stop();
  std::optional<SynthesizeReport> report;
  try {
    report.emplace(synthesize(input, request));
  } catch (const StoppedError&) {
    // Stopped (Ctrl-C, --time-limit): with -o, the best controller evaluated so far is written, whole,
    // with a header that says so; then the stop takes its exit code (130 or 3) in main.
    ctx.progress().clear();
    if (!dist::root()) {
      // Rank 0 writes the best so far.
    } else if (!a.out.empty() && best.controller) {
      Model written = input.model;
      written.robots = file_robots;
      written.controller = *best.controller;
      write_output(a.out, "# `mrsc synth " + a.model + a.given + "` was STOPPED before it ended: this is the best of the " +
                              std::to_string(best.evaluations) + " controllers evaluated (evaluation " + std::to_string(best.evaluation) +
                              ", score " + short_num(best.score) + "), not the method's result.\n" + write_model_yaml(written));
      std::cerr << "wrote the best controller so far to " << a.out << " (score " << short_num(best.score) << ")\n";
    } else if (!a.out.empty()) {
      std::cerr << "no controller was evaluated before the stop: " << a.out << " was not written\n";
    }
    throw;
  }
  const synth::SynthesisResult& r = report->result;
  const std::vector<Finding>& findings = report->findings;
  const int errors = report->errors;
  const std::string& cls = report->controller_class;
  std::vector<std::pair<std::string, std::string>> rows;
  if (report->exact) {
    const AnalysisResult& res = *report->exact;
    rows = {{"P(success)", number_text(res.p_success.value)}, {"P(failure)", number_text(res.p_failure.value)}, {"P(stuck)", number_text(res.p_stuck.value)},
            {"E[rounds]", res.expected_rounds ? number_text(res.expected_rounds->value) : "infinite (P(stuck) > 0)"}};
    if (res.horizon) rows.push_back({"P(success within " + std::to_string(res.horizon->rounds) + ")", number_text(res.horizon->p_success.value)});
  } else {
    const mc::SimulationResult& res = *report->monte_carlo;
    auto ci = [](const mc::ProportionInterval& p) { return number_text(p.estimate) + "  [" + short_num(p.low) + ", " + short_num(p.high) + "]"; };
    rows = {{"P(success)", ci(res.p_success)}, {"P(failure)", ci(res.p_failure)},
            {"P(timeout)", ci(res.p_timeout) + " (not ended after " + std::to_string(res.max_rounds) + " rounds)"},
            {"mean rounds", res.rounds.count ? number_text(res.rounds.mean) + " (over the trials that ended)" : "-"}};
  }
  ctx.computed();

  if (a.json) {
    std::cout << to_json(*report) << "\n";
    return report->exit_code();
  }

  std::cout << "mrsc synth --method " << a.method << ": " << a.model << ", " << r.model.robots << (r.model.robots == 1 ? " robot" : " robots")
            << ", evaluator: " << r.evaluator << (r.noise_floor ? ", " + noise_floor_line(r) : "") << "\n\n";
  std::cout << cls << " controller\n";
  for (const auto& line : report->table()) std::cout << "  " << line << "\n";
  std::cout << "\nDecisions\n";
  for (const auto& d : r.decisions) {
    std::cout << "  [" << d.kind << "] " << d.text << "\n";
    if (!d.candidates.empty()) {
      std::cout << "      candidates" << (d.score.empty() ? "" : " (score: " + d.score + ")") << ":\n";
      for (const auto& c : d.candidates)
        std::cout << "      " << (c.chosen ? "* " : "  ") << c.label << "   " << short_num(c.score)
                  << (c.tiebreak ? "   " + short_num(*c.tiebreak) : "") << "\n";
    }
    for (const auto& rule : d.rules) std::cout << "      " << rule << "\n";
  }
  std::cout << "\nAnalysis (" << r.model.robots << (r.model.robots == 1 ? " robot, " : " robots, ") << (report->exact ? "exact" : "mc") << ")\n";
  for (const auto& [k, v] : rows) std::printf("  %-22s %s\n", k.c_str(), v.c_str());
  std::fflush(stdout);
  std::cout << "\nSynthesis: " << r.evaluations << " evaluation" << (r.evaluations == 1 ? "" : "s") << " (" << r.evaluator << ") in "
            << short_num(r.evaluation_seconds) << " s; " << short_num(r.seconds) << " s in all\n";
  std::cout << "\nFindings: " << errors << " error" << (errors == 1 ? "" : "s") << ", " << count_severity(findings, Severity::Warning)
            << " warning" << (count_severity(findings, Severity::Warning) == 1 ? "" : "s") << ", " << count_severity(findings, Severity::Note)
            << " note" << (count_severity(findings, Severity::Note) == 1 ? "" : "s") << "\n";
  for (const Finding& f : findings) print_finding_line(f);
  if (!a.out.empty()) std::cout << "\nWrote " << a.out << "\n";
  return errors > 0 ? 1 : 0;
}

}  // namespace

void register_synth(CLI::App& app, Runner& run) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth", "Synthesize a controller for the model's world and task (docs/synthesis.md). "
                                                "With --evaluator mc under `mpirun -np K`, the K processes share each "
                                                "evaluation's trials, same results (docs/scaling.md)");
  cmd->add_option("model", a->model, "Model file (mrsc/1 YAML); its controller, if any, is ignored")->required();
  cmd->add_option("--method", a->method, "dact-nois-nocomm (Fig. 4.4), dact-is-nocomm (4.5), dact-nois-comm (4.6), pact-nois-nocomm (4.7)")->required();
  cmd->add_option("-o,--output", a->out, "Write the model with the synthesized controller to this file");
  add_integer(cmd, "--robots", a->robots, 1, kMaxRobots, "Number of robots N for the evaluator and the analysis (the file keeps its own)");
  cmd->add_option("--evaluator", a->evaluator, "exact (the chain) or mc (Monte Carlo)")->capture_default_str();
  cmd->add_flag("--json", a->json, "Print everything as one JSON object");
  cmd->add_option("--alpha", a->alpha, "Keep only (x, a) pairs whose probability of being correct exceeds A (Section 4.2.2.3)");
  cmd->add_option("--noise-floor", a->noise_floor,
                  "Methods 2, 3: treat O(s, x) <= F as x not occurring in s. auto: run the method with F = 0 and with every distinct "
                  "O(s, x) < 1 of the model, keep the result with the best P(success) by the evaluator (the best of these candidates, "
                  "not a global optimum; ties to the lower floor)")
      ->capture_default_str();
  cmd->add_option("--message-set", a->message_set, "Method 3: relative or unique (Fig. 4.6's X_c as written)")->capture_default_str();
  cmd->add_option("--coloring", a->coloring, "Method 3: greedy or exact message colouring")->capture_default_str();
  cmd->add_option("--coloring-time-limit", a->coloring_time_limit, "Method 3: seconds for the exact colouring")->capture_default_str();
  add_integer(cmd, "--max-candidates", a->max_candidates, 0, kIntMax, "Methods 2, 3: candidate observations scored per decision");
  add_integer(cmd, "--max-istates", a->max_istates, 0, kIntMax, "Method 2: internal state values at most");
  add_integer(cmd, "--max-paths", a->max_paths, 1, kIntMax, "Method 2: task paths at most");
  add_integer(cmd, "--max-passes", a->max_passes, 0, kIntMax, "Method 2: passes over the paths at most");
  cmd->add_flag("--always-resolve", a->always_resolve, "Methods 2, 3: resolve every troublesome aliasing / give every state that needs one a message, as Figs. 4.5 and 4.6 do, even when the evaluator prefers not to");
  cmd->add_flag("--refine", a->refine, "Method 2: afterwards re-choose each transition's observation by P(success) of the whole controller");
  cmd->add_option("--optimizer", a->optimizer, "Method 4: ga (Fig. 4.7) or gradient")->capture_default_str();
  add_integer(cmd, "--population", a->population, 0, kIntMax, "GA: population size");
  add_integer(cmd, "--generations", a->generations, 0, kIntMax, "GA: number of generations");
  cmd->add_option("--elite", a->elite, "GA: elite percentage")->capture_default_str();
  cmd->add_option("--mutation", a->mutation, "GA: mutation percentage")->capture_default_str();
  cmd->add_option("--crossover", a->crossover, "GA: crossover percentage")->capture_default_str();
  cmd->add_flag("--no-seed-baseline", a->no_seed_baseline, "GA: do not put the deterministic baseline in the initial population");
  add_integer(cmd, "--seed", a->seed, 0, std::numeric_limits<long long>::max(), "Random seed of the GA, the random starts and Monte Carlo");
  add_integer(cmd, "--digits", a->digits, 0, kIntMax, "Method 4: decimals of the written probabilities");
  cmd->add_option("--algorithm", a->algorithm, "Gradient: lbfgs or mma (MMA whenever --max-expected-rounds is given)")->capture_default_str();
  add_integer(cmd, "--starts", a->starts, 0, kIntMax, "Gradient: starts (the baseline and random points)");
  add_integer(cmd, "--max-evaluations", a->max_evaluations, 0, kIntMax, "Gradient: value-and-gradient evaluations per start");
  cmd->add_option("--lower", a->lower, "Gradient: lower bound of every probability (default 10^-digits)");
  cmd->add_option("--objective", a->objective, "Method 4: success or within (with --horizon)")->capture_default_str();
  add_integer(cmd, "--horizon", a->horizon, 0, std::numeric_limits<long long>::max(), "Method 4: K for --objective within");
  cmd->add_option("--max-expected-rounds", a->max_expected_rounds, "Method 4: the constraint E[rounds] <= T");
  add_integer(cmd, "--trials", a->trials, 1, 1'000'000'000, "mc: trials per evaluation");
  add_integer(cmd, "--threads", a->threads, 0, 1024, "mc: threads (0 = all; more than 4 per hardware thread are clamped)");
  add_integer(cmd, "--max-states", a->max_states, 1, 4'000'000'000LL, "exact: chain states at most");
  add_run_options(cmd, a->run, true);
  add_param_option(cmd, a->run);
  cmd->callback([&run, a, cmd] {
    // Every option that was given (but not where the result goes), so the header says how to rerun it.
    a->given.clear();
    for (const CLI::Option* o : cmd->get_options()) {
      // Not where the result goes, nor how this run is watched: the same options give the same file.
      if (o->get_positional() || o->count() == 0 || o->check_name("--output") || o->check_name("--json") || o->check_name("--help") ||
          o->check_name("--time-limit") || o->check_name("--progress") || o->check_name("--quiet") || o->check_name("--max-input-bytes"))
        continue;
      a->given += " " + o->get_name();
      for (const auto& v : o->results())
        if (v != "true") a->given += " " + v;  // a flag's result is "true": its name says it
    }
    run = [a] { return run_synth(*a); };
  });
}

}  // namespace mrsc::cli
