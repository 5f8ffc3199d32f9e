// `mrsc export MODEL --prism PREFIX [--exact] [--mid-round] [--dot FILE]`: the compiled chain for
// PRISM and Graphviz. The same chain `mrsc analyze` solves; docs/exact-analysis.md shows the PRISM commands.
#include "Commands.hpp"
#include "Output.hpp"

#include "model/Errors.hpp"
#include "verifier/analysis/Analysis.hpp"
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
  bool exact = false;
  bool mid_round = false;
};

template <class Scalar>
int write(const Model& m, const ExportOptions& opt) {
  BuildOptions b;
  b.max_states = static_cast<std::uint64_t>(opt.max_states);
  b.lump = !opt.no_lumping;
  b.track_rules = opt.mid_round;  // the moment chain needs the task states each round passes through
  AbsorbingChain<Scalar> chain = build_chain<Scalar>(m, b);
  if (!opt.dot.empty()) {
    write_dot(m, chain, opt.dot);
    std::cout << "wrote " << opt.dot << " (" << chain.size() << " transient states)\n";
  }
  if (opt.prism.empty()) return 0;
  const std::string exact = opt.exact ? " -exact" : "";
  if (!opt.mid_round) {
    PrismFiles f = write_prism(m, chain, opt.prism);
    std::cout << "wrote " << f.tra << ", " << f.lab << ", " << f.sta << " (" << f.states << " states, " << f.transitions
              << " transitions; state " << chain.size() << " is success, " << chain.size() + 1 << " is failure)\n"
              << "check with: prism -importtrans " << f.tra << " -importlabels " << f.lab << " -dtmc" << exact
              << " -pf 'P=? [ F \"success\" ]'\n";
    return 0;
  }
  MomentChain<Scalar> mc = build_moment_chain(chain);
  PrismFiles f = write_prism_moments(m, chain, mc, opt.prism);
  std::cout << "wrote " << f.tra << ", " << f.lab << ", " << f.sta << ", " << f.srew << " (" << f.states << " states, " << f.transitions
            << " transitions; one round is " << f.steps_per_round << " steps: mrsc's F<=K is PRISM's F<=" << f.steps_per_round << "*K)\n"
            << "check with: prism -importtrans " << f.tra << " -importlabels " << f.lab << " -importstates " << f.sta
            << " -importstaterewards " << f.srew << " -dtmc" << exact << " -pf 'P=? [ F \"success\" ]'\n";
  return 0;
}

int run_export(const ExportOptions& opt) {
  if (opt.prism.empty() && opt.dot.empty()) throw InputError("nothing to export: give --prism PREFIX and/or --dot FILE");
  if (opt.prism.empty() && (opt.exact || opt.mid_round)) throw InputError("--exact and --mid-round shape the --prism files: give --prism PREFIX");
  ReadResult r = load_model(opt.model);
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  if (opt.max_states < 1) throw InputError("--max-states must be at least 1");
  if (!opt.exact) return write<double>(m, opt);
  require_exact_distributions(m);
  return write<mpq_class>(m, opt);
}

}  // namespace

void register_export(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write the compiled chain as PRISM explicit files and/or a Graphviz graph");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_option("--robots", opt->robots, "Number of robots N (overrides the file)");
  cmd->add_option("--prism", opt->prism, "Write PREFIX.tra, PREFIX.lab, PREFIX.sta (and PREFIX.srew with --mid-round)");
  cmd->add_flag("--exact", opt->exact, "Probabilities as exact fractions n/d, for prism -exact (needs exact distributions, as --solver rational)");
  cmd->add_flag("--mid-round", opt->mid_round,
                "Export the moment chain: a state for every task state entered mid-round, a label per task state, every round L steps");
  cmd->add_option("--dot", opt->dot, "Write a Graphviz picture of a small chain");
  cmd->add_option("--max-states", opt->max_states, "Stop building the chain beyond this many states")->capture_default_str();
  cmd->add_flag("--no-lumping", opt->no_lumping, "One chain state per count vector over every internal state, none counted together");
  cmd->callback([&run, opt] { run = [opt] { return run_export(*opt); }; });
}

}  // namespace mrsc::cli
