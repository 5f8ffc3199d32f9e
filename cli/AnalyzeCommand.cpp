// `mrsc analyze MODEL`: the exact analysis (docs/exact-analysis.md) as a table or one JSON object,
// and with --dot/--svg the task DAG's picture. Options go into AnalysisOptions; the rest is verifier/analysis.
#include "Commands.hpp"
#include "Graphviz.hpp"
#include "Output.hpp"
#include "PropertyOutput.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"
#include "mrsc/verifier/analysis/TaskDot.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace mrsc::cli {
namespace {

struct AnalyzeOptions {
  std::string model;
  std::optional<long long> robots;
  std::string solver = "topological";
  long long max_states = 10'000'000;
  std::optional<long long> horizon;
  bool explain = false;
  long long paths = 5;
  bool json = false;
  bool no_lumping = false;
  std::vector<std::string> properties;  // --property, checked as by mrsc query
  std::string dot, svg;                  // --dot FILE, --svg FILE: the task DAG's picture
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

std::string g(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

nlohmann::json num(const Number& n) { return n.value; }

std::string path_text(const Model& m, const FailurePath& p) {
  std::string t = m.state_name(m.task.start);
  for (const auto& step : p.steps)
    t += " --[" + rule_text(m, m.controller->act[static_cast<std::size_t>(step.act)]) + "]--> " + m.state_name(step.entered);
  return t + " --[" + rule_text(m, m.controller->act[static_cast<std::size_t>(p.rule)]) + "]--> fail";
}

nlohmann::json explain_json(const Model& m, const Explanation& e) {
  nlohmann::json j;
  j["p_failure"] = e.p_failure;
  j["p_stuck"] = e.p_stuck;
  nlohmann::json f = nlohmann::json::array();
  for (const auto& x : e.failures) {
    const ActRule& r = m.controller->act[static_cast<std::size_t>(x.rule)];
    nlohmann::json shared = nlohmann::json::array();
    for (StateId s : x.shared_with) shared.push_back(m.state_name(s));
    f.push_back({{"state", m.state_name(x.at)}, {"rule", x.rule + 1}, {"rule_text", rule_text(m, r)}, {"action", m.action_name(r.action)},
                 {"observation", m.obs_name(r.on)}, {"p", x.p}, {"p_shared_observation", x.p_shared},
                 {"observation_shared_with", shared}, {"p_after_move", x.p_after_move}});
  }
  j["failures"] = f;
  nlohmann::json bs = nlohmann::json::object();
  for (const auto& [s, p] : e.failure_by_state) bs[m.state_name(s)] = p;
  j["failure_by_state"] = bs;
  nlohmann::json st = nlohmann::json::array();
  for (const auto& s : e.stuck) st.push_back({{"state", m.state_name(s.state)}, {"p", s.p}, {"chain_states", s.chain_states}});
  j["stuck"] = st;
  nlohmann::json paths = nlohmann::json::array();
  for (const auto& p : e.paths) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& step : p.steps) steps.push_back({{"rule", step.act + 1}, {"entered", m.state_name(step.entered)}});
    paths.push_back({{"steps", steps}, {"fails_in", m.state_name(p.at)}, {"rule", p.rule + 1}, {"p", p.p}, {"text", path_text(m, p)}});
  }
  j["paths"] = paths;
  nlohmann::json flows = nlohmann::json::array();
  for (const auto& f : e.edge_flows) flows.push_back({{"from", m.state_name(f.from)}, {"to", m.state_name(f.to)}, {"p", f.p}});
  j["edge_flows"] = flows;
  j["paths_complete"] = e.paths_complete;
  j["unexplored"] = e.unexplored;
  return j;
}

void print_explanation(const Model& m, const Explanation& e) {
  std::printf("\nwhere P(failure) = %s comes from (task state where the failing action was applied, Act rule)\n", g(e.p_failure).c_str());
  if (e.failures.empty()) std::printf("  (no failures)\n");
  for (const auto& x : e.failures) {
    const ActRule& r = m.controller->act[static_cast<std::size_t>(x.rule)];
    std::string shared;
    for (StateId s : x.shared_with) shared += (shared.empty() ? "" : ", ") + m.state_name(s);
    std::printf("  %-12s %-14s rule %d  %s\n", m.state_name(x.at).c_str(), g(x.p).c_str(), x.rule + 1, rule_text(m, r).c_str());
    if (x.p_shared > 0)
      std::printf("  %-12s %-14s   %s of it through %s, which also occurs in %s (perceptual aliasing)\n", "", "", g(x.p_shared).c_str(),
                  m.obs_name(r.on).c_str(), shared.c_str());
    if (x.p_after_move > 0)
      std::printf("  %-12s %-14s   %s of it applied after another action of the same round had moved the task\n", "", "",
                  g(x.p_after_move).c_str());
  }
  std::printf("\n  by task state\n");
  for (const auto& [s, p] : e.failure_by_state) std::printf("  %-12s %s\n", m.state_name(s).c_str(), g(p).c_str());
  std::printf("\nwhere P(stuck) = %s comes from (task state of the closed classes entered)\n", g(e.p_stuck).c_str());
  if (e.stuck.empty()) std::printf("  (never stuck)\n");
  for (const auto& s : e.stuck) std::printf("  %-12s %-14s %d chain states that never end\n", m.state_name(s.state).c_str(), g(s.p).c_str(), s.chain_states);
  if (!e.paths.empty() || !e.paths_complete) {
    std::printf("\nmost probable failure paths\n");
    for (const auto& p : e.paths) std::printf("  %-14s %s\n", g(p.p).c_str(), path_text(m, p).c_str());
    if (!e.paths_complete) std::printf("  (search stopped: path prefixes with probability %s were not explored; the paths above are lower bounds)\n", g(e.unexplored).c_str());
  }
}

// The --dot and --svg files, opened before the analysis so that a directory that does not exist or a
// missing Graphviz stops the run at once (exit 2); written after it, whole or not at all.
struct Pictures {
  std::optional<OutputFile> dot, svg;
  std::string dot_program;  // Graphviz's dot, for --svg

  explicit Pictures(const AnalyzeOptions& opt) {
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

int run_analyze(const AnalyzeOptions& opt) {
  RunContext ctx(*opt.run, "analyze", opt.json);
  Pictures pictures(opt);
  ReadResult r = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes());
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  AnalysisOptions a;
  a.solver.kind = solver::parse_solver_kind(opt.solver);
  a.solver.stop = ctx.stop();
  a.build.max_states = static_cast<std::uint64_t>(opt.max_states);
  a.build.lump = !opt.no_lumping;
  a.build.stop = ctx.stop();
  if (opt.horizon) a.horizon = static_cast<long>(*opt.horizon);
  std::vector<Property> props;
  if (!opt.properties.empty()) props = load_properties(m, opt.properties, "");  // bad ones stop before the analysis
  AnalysisResult res = analyze(m, a);
  std::optional<QueryResult> query_result;
  if (!props.empty()) {
    QueryOptions q;
    q.solver = a.solver;
    q.build = a.build;
    query_result = query(m, props, q);
  }
  ctx.progress().clear();
  // A probability the doubles cannot hold is named where it is written (stderr, --json too).
  if (res.tiny_probability)
    std::cerr << "warning: " << res.tiny_probability->str() << ": the " << res.solver
              << " solver computes in doubles, where it is 0 or loses digits, so the results may be wrong; "
                 "--solver rational keeps it exactly\n";
  std::optional<Explanation> ex;
  if (opt.explain || pictures.wanted()) {  // the picture's failure, stuck and edge numbers are explain's
    ExplainOptions eo;
    eo.solver = a.solver;
    if (eo.solver.kind == solver::SolverKind::Rational) eo.solver.kind = solver::SolverKind::Topological;
    eo.build = a.build;
    eo.paths = opt.explain ? static_cast<int>(opt.paths) : 0;
    ex = explain(m, eo);
  }
  ctx.computed();
  const nlohmann::json files = pictures.wanted() ? pictures.write(m, res, *ex) : nlohmann::json::array();

  if (opt.json) {
    nlohmann::json j;
    j["model"] = opt.model;
    j["robots"] = res.robots;
    j["p_success"] = num(res.p_success);
    j["p_failure"] = num(res.p_failure);
    j["p_stuck"] = num(res.p_stuck);
    nlohmann::json term = nlohmann::json::object(), reach = nlohmann::json::object();
    for (const auto& [t, p] : res.terminal) term[m.state_name(t)] = num(p);
    for (StateId s = 0; s < m.state_count(); ++s) reach[m.state_name(s)] = num(res.reach[static_cast<std::size_t>(s)]);
    j["terminal"] = term;
    j["reach"] = reach;
    j["expected_rounds"] = res.expected_rounds ? nlohmann::json(res.expected_rounds->value) : nlohmann::json(nullptr);
    j["expected_rounds_success"] = res.expected_rounds_success ? nlohmann::json(res.expected_rounds_success->value) : nlohmann::json(nullptr);
    if (res.horizon)
      j["horizon"] = {{"rounds", res.horizon->rounds},
                      {"p_success", res.horizon->p_success.value},
                      {"p_failure", res.horizon->p_failure.value},
                      {"iterated_rounds", res.horizon->iterated},
                      {"error_bound", res.horizon->bound}};
    j["states"] = res.states;
    j["transitions"] = res.transitions;
    j["stuck_states"] = res.stuck_states;
    j["lumped"] = res.lumped;
    j["underflow"] = res.underflow;
    j["underflow_source"] = res.tiny_probability ? nlohmann::json(res.tiny_probability->str()) : nlohmann::json(nullptr);
    j["solver"] = res.solver;
    j["residual"] = res.residual;
    j["build_seconds"] = res.build_seconds;
    j["solve_seconds"] = res.solve_seconds;
    if (res.p_success.exact) {
      j["p_success_exact"] = res.p_success.exact->get_str();
      j["p_failure_exact"] = res.p_failure.exact->get_str();
      j["p_stuck_exact"] = res.p_stuck.exact->get_str();
      nlohmann::json te = nlohmann::json::object(), re = nlohmann::json::object();
      for (const auto& [t, p] : res.terminal) te[m.state_name(t)] = p.exact->get_str();
      for (StateId s = 0; s < m.state_count(); ++s) re[m.state_name(s)] = res.reach[static_cast<std::size_t>(s)].exact->get_str();
      j["terminal_exact"] = te;
      j["reach_exact"] = re;
      j["expected_rounds_exact"] = res.expected_rounds ? nlohmann::json(res.expected_rounds->exact->get_str()) : nlohmann::json(nullptr);
      j["expected_rounds_success_exact"] =
          res.expected_rounds_success ? nlohmann::json(res.expected_rounds_success->exact->get_str()) : nlohmann::json(nullptr);
    }
    if (ex && opt.explain) j["explain"] = explain_json(m, *ex);
    if (pictures.wanted()) j["files"] = files;
    if (query_result) j["properties"] = properties_json(props, *query_result);
    std::cout << json_text(j) << "\n";
    return query_result ? verdict_exit_code(*query_result) : 0;
  }

  auto line = [](const std::string& label, const Number& n) {
    std::printf("  %-22s %s", label.c_str(), g(n.value).c_str());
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
  for (const auto& [t, p] : res.terminal) std::printf("  %-22s %s\n", m.state_name(t).c_str(), g(p.value).c_str());
  std::printf("\n  %-22s %s\n", "task state", "P(reached)");
  for (StateId s = 0; s < m.state_count(); ++s)
    std::printf("  %-22s %s\n", m.state_name(s).c_str(), g(res.reach[static_cast<std::size_t>(s)].value).c_str());
  if (ex && opt.explain) print_explanation(m, *ex);
  if (!files.empty()) std::printf("\n");
  for (const auto& f : files)
    std::printf("wrote %s (the task DAG: %d states, %zu edges)\n", f["path"].get<std::string>().c_str(), m.state_count(),
                m.task.edges.size());
  if (query_result) {
    std::printf("\n  properties (mrsc query: a chain of %d moments)\n", query_result->moments);
    print_properties(props, *query_result);
    return verdict_exit_code(*query_result);
  }
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand("analyze", "Exact analysis: compile the model into an absorbing Markov chain and solve it");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  cmd->add_option("--solver", opt->solver, "Linear solver: " + solver::solver_kind_names())->capture_default_str();
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building the chain beyond this many states (exit 3)");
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
  cmd->add_flag("--json", opt->json, "Print one JSON object (with --dot/--svg, \"files\": what was written)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "Count robots per internal state even where several act alike (a bigger chain, the same numbers)");
  add_run_options(cmd, opt->run, true);
  cmd->callback([&run, opt] { run = [opt] { return run_analyze(*opt); }; });
}

}  // namespace mrsc::cli
