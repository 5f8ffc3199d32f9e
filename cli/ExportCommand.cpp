// `mrsc export MODEL --prism PREFIX [--exact] [--mid-round] [--dot FILE]`: the compiled chain for
// PRISM and Graphviz (the facade's export, api/Export.hpp); docs/exact-analysis.md shows the PRISM commands.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
#include "mrsc/api/Export.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace mrsc::cli {
namespace {

struct ExportOptions {
  std::string model;
  std::optional<long long> robots;
  std::string prism, dot;
  std::optional<long long> max_states;  // default 10 000 000, with --parametric kParametricMaxStates
  int threads = 0;                       // --threads: building the chain (0 = every hardware thread)
  bool no_lumping = false;
  bool exact = false;
  bool mid_round = false;
  std::vector<std::string> parametric;  // --parametric NAME...
  std::vector<std::string> sent;  // --sent: messages whose sending the moment chain labels
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

int run_export(const ExportOptions& opt) {
  // The export is the facade's (api/Export.hpp); this prints its report.
  ExportRequest request;
  request.robots = opt.robots;
  request.prism = opt.prism;
  request.dot = opt.dot;
  request.max_states = opt.max_states ? static_cast<std::uint64_t>(*opt.max_states) : opt.parametric.empty() ? 10'000'000 : kParametricMaxStates;
  request.threads = opt.threads;
  request.no_lumping = opt.no_lumping;
  request.exact = opt.exact;
  request.mid_round = opt.mid_round;
  request.sent = opt.sent;
  request.parametric = opt.parametric;
  check_export_request(request);
  RunContext ctx(*opt.run, "export", opt.json);
  request.built = [&ctx] { ctx.computed(); };
  request.stop = ctx.stop();
  const ExportReport report = export_model(load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters()), request);
  // A probability the doubles could not hold is named on stderr (and in --json): --exact keeps it.
  if (report.underflow) warn_underflow(report.tiny_probability, "the export writes the chain", "the written probabilities", "--exact");
  if (opt.json) std::cout << to_json(report) << "\n";
  else std::cout << report.text;
  return 0;
}

}  // namespace

void register_export(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write the compiled chain as PRISM explicit files and/or a Graphviz graph");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  cmd->add_option("--prism", opt->prism, "Write PREFIX.tra, PREFIX.lab, PREFIX.sta (and PREFIX.srew with --mid-round)");
  cmd->add_flag("--exact", opt->exact, "Probabilities as exact fractions n/d, for prism -exact (needs exact distributions, as --solver rational)");
  cmd->add_flag("--mid-round", opt->mid_round,
                "Export the moment chain: a state for every task state entered mid-round, a label per task state, every round L steps");
  cmd->add_option("--sent", opt->sent,
                  "With --mid-round: label the moments where message C was sent in the latest round (label and variable sent_C), as query's sent(C); repeatable")
      ->type_name("C");
  cmd->add_option("--parametric", opt->parametric,
                  "With --prism: write PREFIX.pm, a PRISM-language DTMC whose probabilities are rational functions of these model "
                  "parameters (undefined constants, for prism -param)")
      ->type_name("NAME...")
      ->expected(1, -1);
  cmd->add_option("--dot", opt->dot, "Write a Graphviz picture of a small chain");
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL,
              "Stop building the chain beyond this many states (exit 3; default 10000000, with --parametric " + std::to_string(kParametricMaxStates) + ")");
  add_integer(cmd, "--threads", opt->threads, 0, 256,
              "Threads building the chain (0: every hardware thread; the files are the same bytes for any number; "
              "--parametric builds on one)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "One chain state per count vector over every internal state, none counted together");
  cmd->add_flag("--json", opt->json, "Print what was written (paths, kinds, bytes) and the chain's size as one JSON object");
  add_run_options(cmd, opt->run, true);
  add_param_option(cmd, opt->run);
  cmd->callback([&run, opt] { run = [opt] { return run_export(*opt); }; });
}

}  // namespace mrsc::cli
