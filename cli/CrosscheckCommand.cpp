// `mrsc crosscheck MODEL`: the exact analysis and a Monte Carlo run side by side, like with like;
// exit 0 when every Monte Carlo interval covers the exact value, 1 when one does not.
#include "Commands.hpp"
#include "Distributed.hpp"
#include "Output.hpp"
#include "RunControl.hpp"
#include "SimulationArgs.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/api/Crosscheck.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace mrsc::cli {
namespace {

struct CrosscheckArgs {
  std::string model;
  std::shared_ptr<SimulationArgs> simulation = std::make_shared<SimulationArgs>();
  std::string solver = "topological";
  long long max_states = 10'000'000;
  bool json = false;
  bool no_lumping = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

int run_crosscheck(const CrosscheckArgs& args) {
  // The run is the facade's (api/Crosscheck.hpp); the MPI part and the printing are this command's.
  CrosscheckRequest request;
  request.simulation = to_simulation_options(*args.simulation);
  request.solver = args.solver;
  solver::parse_solver_kind(args.solver);  // a bad --solver fails before the model is read
  request.max_states = static_cast<std::uint64_t>(args.max_states);
  request.no_lumping = args.no_lumping;
  RunContext ctx(*args.run, "crosscheck", args.json);
  request.stop = ctx.stop();
  const mc::SimulationOptions& shown = request.simulation;  // the progress line's options
  request.simulation.progress = [&](const mc::SimulationProgress& p) {
    if (p.seconds >= 1.0 && p.trials_done > 0) ctx.progress().show("mrsc crosscheck: " + simulation_progress_text(p, shown));
  };
  request.robots = robots_option(*args.simulation);
  // Under mpirun the ranks share the Monte Carlo trials (each also does the exact side: it is the same).
  dist::JobDistribution job;
  if (dist::size() > 1) request.simulation.distribution = &job;
  const CrosscheckReport report = crosscheck(load_model(args.model, ctx.quiet() || args.json, ctx.max_input_bytes(), ctx.parameters()), request);
  const CrosscheckResult& r = report.result;
  const Model& m = report.model.model;
  ctx.computed();
  const bool agree = r.agree();
  const bool interrupted = r.simulation.interrupted;
  // Stopped during the Monte Carlo run: the comparison over the trials done, marked, exit 130 or 3.
  const int code = report.exit_code();
  if (!dist::root()) {
    // Rank 0 prints; the others only had to take part.
  } else if (r.tiny_probability)
    std::cerr << "warning: " << r.tiny_probability->str()
              << ": Monte Carlo draws with doubles, where it is 0 or loses digits. The comparisons within "
              << r.simulation.max_rounds << " rounds move by less than 1e-290 from it, but "
              << (r.exact.exact ? std::string("Monte Carlo cannot reach what it makes possible")
                                : "the " + r.exact.solver + " solver's values over all rounds (P(success), P(stuck)) may be wrong; "
                                  "--solver rational keeps it exactly")
              << "\n";
  else if (r.exact.underflow)
    std::cerr << "warning: probabilities of the exact side fell below 2e-308 (floating-point underflow): values that small "
                 "may be 0 or inexact; --solver rational is exact\n";
  if (interrupted && dist::root()) std::cerr << "error: " << r.simulation.stopped_by << "\n";

  if (args.json) {
    std::cout << to_json(report) << "\n";
    return code;
  }
  std::printf("%s: exact analysis vs %llu Monte Carlo trials (%d robots, trials cut at %d rounds, seed %llu)\n",
              args.model.c_str(), static_cast<unsigned long long>(r.simulation.trials), m.robots, r.simulation.max_rounds,
              static_cast<unsigned long long>(r.simulation.seed));
  std::printf("  %-34s %-12s %-12s %-27s %-8s %s\n", "quantity", "exact", "estimate", "interval", "z", "verdict");
  for (const auto& c : r.comparisons) {
    char ci[64];
    std::snprintf(ci, sizeof ci, "[%s, %s]", num(c.estimate.low).c_str(), num(c.estimate.high).c_str());
    std::printf("  %-34s %-12s %-12s %-27s %-8s %s\n", c.quantity.c_str(), num(c.exact).c_str(), num(c.estimate.estimate).c_str(), ci,
                num(c.z).c_str(), c.agree ? "agree" : "DISAGREE");
  }
  std::printf("  (%g%% %s intervals; exact: %s solver; over all rounds P(success) = %s, P(stuck) = %s)\n",
              100 * r.simulation.confidence, std::string(mc::method_name(r.simulation.p_success.method)).c_str(), r.exact.solver.c_str(),
              num(r.exact.p_success.value).c_str(), num(r.exact.p_stuck.value).c_str());
  if (interrupted) std::printf("INTERRUPTED after %llu trials: the intervals above are over those trials only\n",
                               static_cast<unsigned long long>(r.simulation.trials));
  std::printf("%s%s\n", agree ? "agree" : "DISAGREE: an interval misses the exact value (expected in about 1 - confidence of runs; rerun with another --seed or more --trials)",
              r.underflow() ? " (but see the underflow warning on stderr)" : "");
  return code;
}

}  // namespace

void register_crosscheck(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CrosscheckArgs>();
  CLI::App* cmd = app.add_subcommand("crosscheck", "Compare the exact analysis with a Monte Carlo run of the same model. "
                                                  "Under `mpirun -np K` the K processes share the Monte Carlo trials, same "
                                                  "results (docs/scaling.md)");
  cmd->add_option("model", args->model, "Model file (mrsc/1 YAML)")->required();
  add_simulation_options(cmd, args->simulation);
  cmd->add_option("--solver", args->solver, "Linear solver of the exact side: " + solver::solver_kind_names())->capture_default_str();
  add_integer(cmd, "--max-states", args->max_states, 1, 4'000'000'000LL, "Stop building the chain beyond this many states (exit 3)");
  cmd->add_flag("--no-lumping", args->no_lumping, "Exact side: count robots per internal state even where several act alike");
  add_run_options(cmd, args->run, true);
  add_param_option(cmd, args->run);
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_crosscheck(*args); }; });
}

}  // namespace mrsc::cli
