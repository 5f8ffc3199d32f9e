// `mrsc export MODEL --prism PREFIX [--dot FILE]`: the compiled chain for PRISM and Graphviz.
// The same chain `mrsc analyze` solves; docs/exact-analysis.md shows the PRISM command.
#include "Commands.hpp"
#include "Output.hpp"

#include "model/Errors.hpp"
#include "verifier/analysis/Export.hpp"

#include <iostream>

namespace mrsc::cli {
namespace {

struct ExportOptions {
  std::string model;
  std::optional<long long> robots;
  std::string prism, dot;
  long long max_states = 10'000'000;
  bool no_lumping = false;
};

int run_export(const ExportOptions& opt) {
  if (opt.prism.empty() && opt.dot.empty()) throw InputError("nothing to export: give --prism PREFIX and/or --dot FILE");
  ReadResult r = load_model(opt.model);
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  if (opt.max_states < 1) throw InputError("--max-states must be at least 1");
  BuildOptions b;
  b.max_states = static_cast<std::uint64_t>(opt.max_states);
  b.lump = !opt.no_lumping;
  AbsorbingChain<double> chain = build_chain<double>(m, b);
  if (!opt.dot.empty()) {
    write_dot(m, chain, opt.dot);
    std::cout << "wrote " << opt.dot << " (" << chain.size() << " transient states)\n";
  }
  if (!opt.prism.empty()) {
    PrismFiles f = write_prism(m, chain, opt.prism);
    std::cout << "wrote " << f.tra << ", " << f.lab << ", " << f.sta << " (" << f.states << " states, " << f.transitions
              << " transitions; state " << chain.size() << " is success, " << chain.size() + 1 << " is failure)\n"
              << "check with: prism -importtrans " << f.tra << " -importlabels " << f.lab << " -dtmc -pf 'P=? [ F \"success\" ]'\n";
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write the compiled chain as PRISM explicit files and/or a Graphviz graph");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_option("--robots", opt->robots, "Number of robots N (overrides the file)");
  cmd->add_option("--prism", opt->prism, "Write PREFIX.tra, PREFIX.lab, PREFIX.sta");
  cmd->add_option("--dot", opt->dot, "Write a Graphviz picture of a small chain");
  cmd->add_option("--max-states", opt->max_states, "Stop building the chain beyond this many states")->capture_default_str();
  cmd->add_flag("--no-lumping", opt->no_lumping, "One chain state per count vector over every internal state, none counted together");
  cmd->callback([&run, opt] { run = [opt] { return run_export(*opt); }; });
}

}  // namespace mrsc::cli
