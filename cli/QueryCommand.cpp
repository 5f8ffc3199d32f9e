// `mrsc query MODEL 'PROPERTY'...`: PCTL-style properties checked exactly on the model's moment chain
// (docs/exact-analysis.md, "Properties"). Options go into QueryOptions; everything else is verifier/analysis.
#include "Commands.hpp"
#include "Output.hpp"
#include "PropertyOutput.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <cstdio>
#include <iostream>

namespace mrsc::cli {
namespace {

struct QueryCommandOptions {
  std::string model;
  std::vector<std::string> properties;
  std::string file;
  std::optional<long long> robots;
  std::string solver = "topological";
  long long max_states = 10'000'000;
  long long threads = 0;  // building and solving the chain (0: every hardware thread)
  bool no_lumping = false;
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

int run_query(const QueryCommandOptions& opt) {
  RunContext ctx(*opt.run, "query", opt.json);
  LoadedModel r = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters());
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  std::vector<Property> props = load_properties(m, opt.properties, opt.file);
  QueryOptions q;
  q.solver.kind = solver::parse_solver_kind(opt.solver);
  q.solver.stop = ctx.stop();
  q.build.max_states = static_cast<std::uint64_t>(opt.max_states);
  q.build.lump = !opt.no_lumping;
  q.build.threads = static_cast<int>(opt.threads);
  q.solver.threads = static_cast<int>(opt.threads);
  q.build.stop = ctx.stop();
  QueryResult res = query(m, props, q);
  ctx.computed();
  // As analyze: a probability the doubles could not hold is named on stderr, and --json says so too.
  if (res.underflow) warn_underflow(res.tiny_probability, "the " + res.solver + " solver computes", "the values and verdicts", "--solver rational");
  if (opt.json) {
    nlohmann::json j;
    j["model"] = opt.model;
    j["robots"] = m.robots;
    j["states"] = res.states;
    j["moments"] = res.moments;
    j["lumped"] = res.lumped;
    j["underflow"] = res.underflow;
    j["underflow_source"] = res.tiny_probability ? nlohmann::json(res.tiny_probability->str()) : nlohmann::json(nullptr);
    j["solver"] = res.solver;
    j["residual"] = res.residual;
    j["build_seconds"] = res.build_seconds;
    j["check_seconds"] = res.check_seconds;
    j["properties"] = properties_json(props, res);
    std::cout << json_text(j) << "\n";
    return verdict_exit_code(res);
  }
  std::printf("%s%s\n", opt.model.c_str(), m.name.empty() ? "" : (" \"" + m.name + "\"").c_str());
  std::printf("  robots                 %d\n", m.robots);
  std::printf("  chain                  %d round starts, %d moments (with the task states entered mid-round)%s\n", res.states,
              res.moments, res.per_istate ? "; per internal state, since a property counts robots" : "");
  std::printf("  solver                 %s, residual %.3g%s\n\n", res.solver.c_str(), res.residual, res.exact ? " (verified exactly)" : "");
  print_properties(props, res);
  return verdict_exit_code(res);
}

}  // namespace

void register_query(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<QueryCommandOptions>();
  CLI::App* cmd = app.add_subcommand("query", "Check PCTL-style properties (P=? [ F success ], P>=0.9 [ F<=200 S5 ], R{\"rounds\"}=? [ F success ])");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_option("property", opt->properties, "Properties, each one argument (quote it): see docs/exact-analysis.md, \"Properties\"");
  cmd->add_option("--properties", opt->file, "Also read properties from FILE, one a line (// starts a comment line)");
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  cmd->add_option("--solver", opt->solver, "Linear solver: " + solver::solver_kind_names() + " (rational: exact fractions)")->capture_default_str();
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building the chain beyond this many states (exit 3)");
  add_integer(cmd, "--threads", opt->threads, 0, 256,
              "Threads building and solving the chain (0: every hardware thread; the chain and results are the same for any number)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "Count robots per internal state even where several act alike (always so when a property counts robots)");
  cmd->add_flag("--json", opt->json, "Print one JSON object");
  add_run_options(cmd, opt->run, true);
  add_param_option(cmd, opt->run);
  cmd->callback([&run, opt] { run = [opt] { return run_query(*opt); }; });
}

}  // namespace mrsc::cli
