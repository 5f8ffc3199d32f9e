// `mrsc simulate MODEL`: Monte Carlo estimates of P(success), P(failure), rounds and reach, with
// confidence intervals (the dissertation's Fig. 4.2 over docs/semantics.md; lib/montecarlo).
#include "Commands.hpp"
#include "Distributed.hpp"
#include "Output.hpp"
#include "RunControl.hpp"
#include "SimulationArgs.hpp"
#include "SimulationPart.hpp"
#include "SimulationReport.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/montecarlo/Simulate.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace mrsc::cli {
namespace {

struct SimulateArgs {
  std::string model;
  std::shared_ptr<SimulationArgs> options = std::make_shared<SimulationArgs>();
  bool json = false;
  std::optional<std::string> shard, out;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

// --shard: the part file on stdout or in --out (rank 0 only), for `mrsc merge`.
void write_part(const SimulateArgs& args, const LoadedModel& read, const mc::SimulationOptions& options,
                const dist::JobDistribution& job, const mc::SimulationResult& r, const mc::TrialCounts& counts) {
  SimulationPart part;
  part.model = summarize_model(read);
  part.digest = model_digest(read.model);
  part.robots = r.robots;
  part.options = options;
  part.planned = job.planned();
  part.shard = job.shard();
  part.range = job.shard_range();
  part.counts = counts;
  part.threads = r.threads;
  part.interrupted = r.interrupted;
  part.stopped_by = r.stopped_by;
  const std::string text = part_text(part);
  if (!dist::root()) return;
  if (!args.out) {
    std::cout << text;
    return;
  }
  OutputFile file(*args.out);
  file.write(text);
  file.commit();
}

int run_simulate(const SimulateArgs& args) {
  mc::SimulationOptions options = to_simulation_options(*args.options);  // before reading the model: bad options fail fast
  std::optional<dist::Shard> shard;
  if (args.shard) shard = dist::parse_shard(*args.shard);
  if (args.out && !shard) throw InputError("--out needs --shard (it names the part file of the shard)");
  RunContext ctx(*args.run, "simulate", args.json);
  // With --json the model's warnings go into the object, as with `mrsc check --json`.
  LoadedModel read = load_model(args.model, ctx.quiet() || args.json || shard, ctx.max_input_bytes(), ctx.parameters());
  Model& model = read.model;
  apply_robots(model, robots_option(*args.options));
  require_controller(model);
  // An output file that cannot be created fails now, not after the trials.
  std::optional<OutputFile> probe;
  if (args.out && dist::root()) probe.emplace(*args.out);
  probe.reset();

  options.progress = [&](const mc::SimulationProgress& p) {
    if (p.seconds >= 1.0 && p.trials_done > 0) ctx.progress().show("mrsc " + simulation_progress_text(p, options));
  };
  options.stop_condition = ctx.stop();
  // The trials of this rank of this shard; counts summed over the ranks (cli/Distributed.hpp).
  dist::JobDistribution job(shard.value_or(dist::Shard{}));
  // A single process keeps the trials' own path: nothing to split or add up.
  if (shard || dist::size() > 1) options.distribution = &job;
  // The run is the facade's (api/Facade.hpp); the shard and MPI parts are this command's.
  SimulateRequest request;
  request.options = options;
  const SimulateReport report = simulate(read, request);
  const mc::SimulationResult& result = report.result;
  ctx.computed();
  const ModelSummary& summary = report.model;
  if (dist::root()) print_simulation_notes(summary, options, result, ctx.quiet());
  if (shard) {
    write_part(args, read, options, job, result, job.counts());
  } else if (args.json) {
    print_simulation_json(summary, result);
  } else {
    print_simulation_text(summary, result);
  }
  // Interrupted: the estimate over the trials done is printed, and the exit code says it is partial.
  if (result.interrupted) return result.interrupted_by_signal ? 130 : 3;
  return 0;
}

}  // namespace

void register_simulate(CLI::App& app, Runner& run) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Estimate P(success), P(failure), rounds and reach by Monte Carlo trials (Fig. 4.2), with intervals. "
                  "Under `mpirun -np K` the K processes share the trials and print, from rank 0, the same numbers as "
                  "one process (docs/scaling.md)");
  cmd->add_option("model", args->model, "Model file (mrsc/1 YAML)")->required();
  add_simulation_options(cmd, args->options);
  add_run_options(cmd, args->run, true);
  add_param_option(cmd, args->run);
  cmd->add_flag("--json", args->json, "Print the results as one JSON object (model warnings included in it)");
  cmd->add_option_function<std::string>(
         "--shard", [args](const std::string& v) { args->shard = v; },
         "Run piece I (0 .. K-1) of K of the trials and print its counts as a part file (JSON) for `mrsc merge`, "
         "which gives exactly the output of the whole run: for job arrays without MPI (docs/scaling.md)")
      ->type_name("I/K");
  cmd->add_option_function<std::string>(
         "--out", [args](const std::string& v) { args->out = v; }, "With --shard: write the part file here (whole or not at all) instead of stdout")
      ->type_name("FILE");
  cmd->callback([&run, args] { run = [args] { return run_simulate(*args); }; });
}

}  // namespace mrsc::cli
