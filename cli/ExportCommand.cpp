// `mrsc export MODEL --prism PREFIX [--dot FILE]`: the compiled chain for PRISM and Graphviz.
// The same chain `mrsc analyze` solves; docs/exact-analysis.md shows the PRISM command.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "model/Errors.hpp"
#include "verifier/analysis/Export.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace mrsc::cli {
namespace {

struct ExportOptions {
  std::string model;
  std::optional<long long> robots;
  std::string prism, dot;
  long long max_states = 10'000'000;
  bool no_lumping = false;
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

int run_export(const ExportOptions& opt) {
  if (opt.prism.empty() && opt.dot.empty()) throw InputError("nothing to export: give --prism PREFIX and/or --dot FILE");
  RunContext ctx(*opt.run, "export", opt.json);
  ReadResult r = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes());
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  BuildOptions b;
  b.max_states = static_cast<std::uint64_t>(opt.max_states);
  b.lump = !opt.no_lumping;
  b.stop = ctx.stop();
  AbsorbingChain<double> chain = build_chain<double>(m, b);
  ctx.computed();
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  std::string text;
  if (!opt.dot.empty()) {
    const std::uint64_t bytes = write_dot(m, chain, opt.dot);
    files.push_back({{"path", opt.dot}, {"kind", "dot"}, {"bytes", bytes}});
    text += "wrote " + opt.dot + " (" + std::to_string(chain.size()) + " transient states)\n";
  }
  if (!opt.prism.empty()) {
    PrismFiles f = write_prism(m, chain, opt.prism);
    files.push_back({{"path", f.tra}, {"kind", "prism-transitions"}, {"bytes", f.tra_bytes}});
    files.push_back({{"path", f.lab}, {"kind", "prism-labels"}, {"bytes", f.lab_bytes}});
    files.push_back({{"path", f.sta}, {"kind", "prism-states"}, {"bytes", f.sta_bytes}});
    text += "wrote " + f.tra + ", " + f.lab + ", " + f.sta + " (" + std::to_string(f.states) + " states, " +
            std::to_string(f.transitions) + " transitions; state " + std::to_string(chain.size()) + " is success, " +
            std::to_string(chain.size() + 1) + " is failure)\n" + "check with: prism -importtrans " + f.tra +
            " -importlabels " + f.lab + " -dtmc -pf 'P=? [ F \"success\" ]'\n";
  }
  if (opt.json) {
    nlohmann::ordered_json j;
    j["model"] = opt.model;
    j["robots"] = m.robots;
    j["states"] = chain.size();
    j["transitions"] = chain.transition_count();
    j["lumped"] = !chain.representative.empty();
    j["files"] = files;
    std::cout << json_text(j) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write the compiled chain as PRISM explicit files and/or a Graphviz graph");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  cmd->add_option("--prism", opt->prism, "Write PREFIX.tra, PREFIX.lab, PREFIX.sta");
  cmd->add_option("--dot", opt->dot, "Write a Graphviz picture of a small chain");
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building the chain beyond this many states (exit 3)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "One chain state per count vector over every internal state, none counted together");
  cmd->add_flag("--json", opt->json, "Print what was written (paths, kinds, bytes) and the chain's size as one JSON object");
  add_run_options(cmd, opt->run, true);
  cmd->callback([&run, opt] { run = [opt] { return run_export(*opt); }; });
}

}  // namespace mrsc::cli
