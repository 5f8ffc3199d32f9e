// `mrsc analyze MODEL`: the exact analysis (docs/exact-analysis.md) as a table or one JSON object,
// and with --dot/--svg the task DAG's picture. Options go into AnalysisOptions; the rest is verifier/analysis.
#include "Commands.hpp"
#include "Graphviz.hpp"
#include "Output.hpp"
#include "PropertyOutput.hpp"
#include "RunControl.hpp"

#include "mrsc/api/Json.hpp"
#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
#include "mrsc/verifier/analysis/TaskDot.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace mrsc::cli {
namespace {

struct AnalyzeArgs {
  std::string model;
  std::optional<long long> robots;
  std::string solver = "topological";
  std::optional<long long> max_states;  // default 10 000 000, with --parametric kParametricMaxStates
  std::vector<std::string> parametric;
  std::optional<long long> horizon;
  bool explain = false;
  long long paths = 5;
  bool json = false;
  bool no_lumping = false;
  int threads = 0;                       // --threads: building the chain (0 = every hardware thread)
  std::vector<std::string> properties;  // --property, checked as by mrsc query
  std::string dot, svg;                  // --dot FILE, --svg FILE: the task DAG's picture
  std::vector<std::string> param_ranges; // the --param NAME=LOW:HIGH among the run's --param (run_analyze)
  double bound_gap = 1e-3;
  CLI::Option* bound_gap_option = nullptr;  // to tell a --bound-gap given without an interval
  double rounds_gap = 1e-2;
  CLI::Option* rounds_gap_option = nullptr;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

void print_explanation(const Model& m, const Explanation& e) {
  std::printf("\nwhere P(failure) = %s comes from (task state where the failing action was applied, Act rule)\n", number_text(e.p_failure).c_str());
  if (e.failures.empty()) std::printf("  (no failures)\n");
  for (const auto& x : e.failures) {
    const ActRule& r = m.controller->act[static_cast<std::size_t>(x.rule)];
    std::string shared;
    for (StateId s : x.shared_with) shared += (shared.empty() ? "" : ", ") + m.state_name(s);
    std::printf("  %-12s %-14s rule %d  %s\n", m.state_name(x.at).c_str(), number_text(x.p).c_str(), x.rule + 1, rule_text(m, r).c_str());
    if (x.p_shared > 0)
      std::printf("  %-12s %-14s   %s of it through %s, which also occurs in %s (perceptual aliasing)\n", "", "", number_text(x.p_shared).c_str(),
                  m.obs_name(r.on).c_str(), shared.c_str());
    if (x.p_after_move > 0)
      std::printf("  %-12s %-14s   %s of it applied after another action of the same round had moved the task\n", "", "",
                  number_text(x.p_after_move).c_str());
  }
  std::printf("\n  by task state\n");
  for (const auto& [s, p] : e.failure_by_state) std::printf("  %-12s %s\n", m.state_name(s).c_str(), number_text(p).c_str());
  std::printf("\nwhere P(stuck) = %s comes from (task state of the closed classes entered)\n", number_text(e.p_stuck).c_str());
  if (e.stuck.empty()) std::printf("  (never stuck)\n");
  for (const auto& s : e.stuck) std::printf("  %-12s %-14s %d chain states that never end\n", m.state_name(s.state).c_str(), number_text(s.p).c_str(), s.chain_states);
  if (!e.paths.empty() || !e.paths_complete) {
    std::printf("\nmost probable failure paths\n");
    for (const auto& p : e.paths) std::printf("  %-14s %s\n", number_text(p.p).c_str(), path_text(m, p).c_str());
    if (!e.paths_complete) std::printf("  (search stopped: path prefixes with probability %s were not explored; the paths above are lower bounds)\n", number_text(e.unexplored).c_str());
  }
}

void print_bounds(const AnalyzeReport& rep) {
  const BoxBoundsResult& b = *rep.bounds;
  auto at = [&](const BoxPoint& p) {
    std::string s;
    for (std::size_t k = 0; k < rep.bound_names.size(); ++k) s += (k ? ", " : "") + rep.bound_names[k] + " = " + number_text(p.point[k]);
    return s;
  };
  std::string names;
  for (const std::string& n : rep.bound_names) names += (names.empty() ? "" : ", ") + n;
  std::printf("\n  bounds valid at every point of the box of %s (interval chain, IMC relaxation, branch and bound)\n", names.c_str());
  std::printf("  %-22s [%s, %s]\n", "P(success)", number_text(b.success.low).c_str(), number_text(b.success.high).c_str());
  std::printf("  %-22s [%s, %s]\n", "P(failure)", number_text(b.failure.low).c_str(), number_text(b.failure.high).c_str());
  std::printf("  %-22s %s at %s\n", "lowest P(success) found", number_text(b.worst.p_success).c_str(), at(b.worst).c_str());
  std::printf("  %-22s %s at %s\n", "highest found", number_text(b.best.p_success).c_str(), at(b.best).c_str());
  auto rounds = [](double x) { return std::isinf(x) ? std::string("infinite") : number_text(x); };
  std::printf("  %-22s [%s, %s]%s\n", "E[rounds]", rounds(b.rounds.low).c_str(), rounds(b.rounds.high).c_str(),
              std::isinf(b.rounds.high) && !std::isinf(b.rounds.low) ? "   (no finite upper bound: P(stuck) may be > 0 in the box)" : "");
  std::printf("  %-22s %s at %s; highest %s at %s\n", "E[rounds] found", rounds(b.rounds_lowest.expected_rounds).c_str(),
              at(b.rounds_lowest).c_str(), rounds(b.rounds_highest.expected_rounds).c_str(), at(b.rounds_highest).c_str());
  const double gap = std::max(b.gap_low, b.gap_high);
  if (b.reached)
    std::printf("  %-22s %.3g after %d boxes, %d exact evaluations, %.2f s\n", "gap", gap, b.boxes, b.evaluations, b.seconds);
  else
    std::printf("  %-22s gap not reached: %.3g after %.3g s (%d boxes, %d exact evaluations)\n", "gap", gap, b.seconds, b.boxes, b.evaluations);
  const double rgap = std::max(b.rounds_gap_low, b.rounds_gap_high);
  std::printf("  %-22s %s relative%s (%d more boxes)\n", "E[rounds] gap", std::isinf(rgap) ? "infinite" : number_text(rgap).c_str(),
              b.rounds_reached ? "" : ", gap not reached", b.rounds_boxes);
  if (!b.converged)
    std::printf("  %-22s some interval-chain iterations stopped before converging: sound, but looser than they could be\n", "note:");
}

// --parametric: the functions, and their value at the current point (checked against the rational solver).
void print_parametric(const ParametricResult& p) {
  std::string names, at;
  for (std::size_t k = 0; k < p.parameters.free.size(); ++k) {
    const std::string& name = p.parameters.names[static_cast<std::size_t>(p.parameters.free[k])];
    names += (k ? ", " : "") + name;
    at += (k ? ", " : "") + name + " = " + exact_text(p.point[k]);
  }
  std::printf("\n  P(success) as a function of %s (degree %d/%d; sympy syntax):\n    %s\n", names.c_str(), p.p_success.numerator_degree(),
              p.p_success.denominator_degree(), p.p_success.sympy().c_str());
  std::printf("  P(failure) as a function of %s:\n    %s\n", names.c_str(), p.p_failure.sympy().c_str());
  std::string v = p.p_success_at_point.get_str();
  if (v.size() > 60) v = "a fraction of " + std::to_string(v.size() - 1) + " digits";
  std::printf("  at %s: P(success) = %s = %s, %s\n", at.c_str(), v.c_str(), number_text(p.p_success_at_point.get_d()).c_str(),
              p.checked ? "equal to the rational solver's (checked)" : "not checked");
  std::printf("  (a chain of %d states and %d components, built in %.3f s, eliminated in %.3f s)\n\n", p.states, p.components, p.build_seconds,
              p.solve_seconds);
}

// The --dot and --svg files, opened before the analysis so that a directory that does not exist or a
// missing Graphviz stops the run at once (exit 2); written after it, whole or not at all.
struct Pictures {
  std::optional<OutputFile> dot, svg;
  std::string dot_program;  // Graphviz's dot, for --svg

  explicit Pictures(const AnalyzeArgs& opt) {
    if (!opt.dot.empty() && opt.dot == opt.svg) throw InputError("--dot and --svg name the same file, " + opt.dot);
    if (!opt.svg.empty()) dot_program = require_graphviz_dot("--svg");
    if (!opt.dot.empty()) dot.emplace(opt.dot);
    if (!opt.svg.empty()) svg.emplace(opt.svg);
  }
  bool wanted() const { return dot || svg; }

  // Draws the picture, then commits both files: a failing dot leaves neither written.
  nlohmann::json write(const Model& m, const AnalysisResult& res, const Explanation& ex) {
    const std::string text = task_dot(m, res, ex);
    std::string drawn;
    if (svg) drawn = render_svg(dot_program, text);
    nlohmann::json files = nlohmann::json::array();
    if (dot) {
      dot->write(text);
      files.push_back(written_file<nlohmann::json>(dot->path(), "dot", dot->commit()));
    }
    if (svg) {
      svg->write(drawn);
      files.push_back(written_file<nlohmann::json>(svg->path(), "svg", svg->commit()));
    }
    return files;
  }
};

int run_analyze(const AnalyzeArgs& given) {
  // Here --param takes both forms: NAME=LOW:HIGH asks for bounds over that interval (the facade's),
  // NAME=VALUE sets a value as on every command (RunContext).
  AnalyzeArgs opt = given;
  opt.run = std::make_shared<RunArgs>(*given.run);
  opt.run->params.clear();
  for (const std::string& text : given.run->params) {
    if (parse_parameter_interval(text)) opt.param_ranges.push_back(text);
    else opt.run->params.push_back(text);
  }
  if (opt.param_ranges.empty() && opt.bound_gap_option && opt.bound_gap_option->count() > 0)
    throw InputError("--bound-gap needs a box to bound over: --param NAME=LOW:HIGH");
  if (opt.param_ranges.empty() && opt.rounds_gap_option && opt.rounds_gap_option->count() > 0)
    throw InputError("--rounds-gap needs a box to bound over: --param NAME=LOW:HIGH");
  RunContext ctx(*opt.run, "analyze", opt.json);
  Pictures pictures(opt);
  // The computation is the facade's (api/Facade.hpp); this prints its report.
  AnalyzeRequest request;
  request.robots = opt.robots;
  request.solver = opt.solver;
  request.max_states = static_cast<std::uint64_t>(opt.max_states.value_or(10'000'000));
  request.parametric = opt.parametric;
  request.parametric_max_states = opt.max_states ? static_cast<std::uint64_t>(*opt.max_states) : kParametricMaxStates;
  if (opt.horizon) request.horizon = static_cast<long>(*opt.horizon);
  request.explain = opt.explain;
  request.paths = static_cast<int>(opt.paths);
  request.no_lumping = opt.no_lumping;
  request.threads = opt.threads;
  request.properties = opt.properties;
  request.picture = pictures.wanted();
  request.stop = ctx.stop();
  request.param_ranges = opt.param_ranges;
  request.bound_gap = opt.bound_gap;
  request.rounds_gap = opt.rounds_gap;
  const AnalyzeReport rep = analyze(load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters()), request);
  const Model& m = rep.model.model;
  const AnalysisResult& res = rep.result;
  const std::vector<Property>& props = rep.properties;
  const std::optional<QueryResult>& query_result = rep.query;
  const std::optional<Explanation>& ex = rep.explanation;
  ctx.progress().clear();
  // A probability the doubles cannot hold is named where it is written (stderr, --json too).
  if (res.tiny_probability) warn_underflow(res.tiny_probability, "the " + res.solver + " solver computes", "the results", "--solver rational");
  ctx.computed();
  const nlohmann::json files = pictures.wanted() ? pictures.write(m, res, *ex) : nlohmann::json::array();

  if (opt.json) {
    nlohmann::json j = analyze_json(rep);
    if (pictures.wanted()) j["files"] = files;
    std::cout << json_text(j) << "\n";
    return rep.exit_code();
  }

  auto line = [](const std::string& label, const Number& n) {
    std::printf("  %-22s %s", label.c_str(), number_text(n.value).c_str());
    if (n.exact) {
      std::string q = n.exact->get_str();
      if (q.size() <= 60) std::printf("   (exactly %s)", q.c_str());
      else std::printf("   (exactly a fraction of %zu digits: see --json)", q.size() - 1);
    }
    std::printf("\n");
  };
  std::printf("%s%s\n", opt.model.c_str(), m.name.empty() ? "" : (" \"" + m.name + "\"").c_str());
  std::printf("  robots                 %d\n", res.robots);
  std::printf("  chain                  %d states, %lld transitions, built in %.3f s%s\n", res.states,
              static_cast<long long>(res.transitions), res.build_seconds,
              res.lumped ? " (internal states that act alike are counted together; --no-lumping)" : "");
  std::printf("  solver                 %s, residual %.3g%s, solved in %.3f s\n", res.solver.c_str(), res.residual,
              res.exact ? " (verified exactly)" : "", res.solve_seconds);
  std::printf("\n");
  line("P(success)", res.p_success);
  line("P(failure)", res.p_failure);
  line("P(stuck)", res.p_stuck);
  if (rep.parametric) print_parametric(*rep.parametric);
  if (res.stuck_states > 0)
    std::printf("  %-22s %d chain states cannot end (see mrsc check)\n", "", res.stuck_states);
  if (res.underflow)
    std::printf("  %-22s some probabilities fell below 2e-308 (floating-point underflow): a value printed as 0,\n"
                "  %-22s or below about 1e-290, may be inexact or not 0 at all; --solver rational is exact\n", "warning:", "");
  if (res.expected_rounds) line("E[rounds]", *res.expected_rounds);
  else std::printf("  %-22s infinite (P(stuck) > 0)\n", "E[rounds]");
  if (res.expected_rounds_success) line("E[rounds | success]", *res.expected_rounds_success);
  else std::printf("  %-22s undefined (P(success) = 0)\n", "E[rounds | success]");
  if (res.horizon) {
    line("P(success within " + std::to_string(res.horizon->rounds) + ")", res.horizon->p_success);
    line("P(failure within " + std::to_string(res.horizon->rounds) + ")", res.horizon->p_failure);
    if (res.horizon->iterated < res.horizon->rounds)
      std::printf("  %-22s iterated %ld rounds; later rounds add at most %.3g\n", "", res.horizon->iterated, res.horizon->bound);
  }
  std::printf("\n  %-22s %s\n", "terminal state", "P(ending there)");
  for (const auto& [t, p] : res.terminal) std::printf("  %-22s %s\n", m.state_name(t).c_str(), number_text(p.value).c_str());
  std::printf("\n  %-22s %s\n", "task state", "P(reached)");
  for (StateId s = 0; s < m.state_count(); ++s)
    std::printf("  %-22s %s\n", m.state_name(s).c_str(), number_text(res.reach[static_cast<std::size_t>(s)].value).c_str());
  if (ex && opt.explain) print_explanation(m, *ex);
  if (!files.empty()) std::printf("\n");
  for (const auto& f : files)
    std::printf("wrote %s (the task DAG: %d states, %zu edges)\n", f["path"].get<std::string>().c_str(), m.state_count(),
                m.task.edges.size());
  if (rep.bounds) print_bounds(rep);
  if (query_result) {
    std::printf("\n  properties (mrsc query: a chain of %d moments)\n", query_result->moments);
    print_properties(props, *query_result);
    return verdict_exit_code(*query_result);
  }
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand("analyze", "Exact analysis: compile the model into an absorbing Markov chain and solve it");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  cmd->add_option("--solver", opt->solver, "Linear solver: " + solver::solver_kind_names())->capture_default_str();
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL,
              "Stop building the chain beyond this many states (exit 3; default 10000000, with --parametric " + std::to_string(kParametricMaxStates) + ")");
  add_integer(cmd, "--threads", opt->threads, 0, 256,
              "Threads building and solving the chain (0: every hardware thread; the chain and results are the same for any number)");
  add_integer(cmd, "--horizon", opt->horizon, 0, 100'000'000, "Also report P(success/failure within K rounds)");
  cmd->add_flag("--explain", opt->explain, "Also split P(failure) and P(stuck) by task state and rule, with the most probable failure paths");
  add_integer(cmd, "--paths", opt->paths, 0, 100000, "With --explain: how many failure paths to list");
  cmd->add_option("--property", opt->properties, "Also check a property, as mrsc query does (repeatable; exit 1 when a bound does not hold)")
      ->allow_extra_args(false);
  cmd->add_option("--dot", opt->dot,
                  "Also write the task DAG as a Graphviz file: P(reached) per task state, P(moving along it) per edge, "
                  "the failure and stuck mass ending in each state (red)")
      ->type_name("FILE");
  cmd->add_option("--svg", opt->svg, std::string("Also write that picture drawn as SVG by Graphviz's dot (Debian package ") + kGraphvizPackage + ")")
      ->type_name("FILE");
  cmd->add_option("--parametric", opt->parametric,
                  "Also give P(success) and P(failure) as exact rational functions of these model parameters (the others at their "
                  "values), checked at the current point against the rational solver")
      ->type_name("NAME...")
      ->expected(1, -1);
  cmd->add_flag("--json", opt->json, "Print one JSON object (with --dot/--svg, \"files\": what was written)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "Count robots per internal state even where several act alike (a bigger chain, the same numbers)");
  opt->bound_gap_option = cmd->add_option("--bound-gap", opt->bound_gap, "With --param: refine the P(success) bounds until each is within this of a point's exact value")
      ->check(real_range(1e-12, 1.0))
      ->capture_default_str();
  opt->rounds_gap_option =
      cmd->add_option("--rounds-gap", opt->rounds_gap,
                      "With --param: then refine the E[rounds] bounds until each is within this fraction of a point's exact E[rounds]")
          ->check(real_range(1e-12, 1.0))
          ->capture_default_str();
  add_run_options(cmd, opt->run, true);
  add_param_option(cmd, opt->run, true);
  cmd->callback([&run, opt] { run = [opt] { return run_analyze(*opt); }; });
}

}  // namespace mrsc::cli
