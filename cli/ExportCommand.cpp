// `mrsc export MODEL --prism PREFIX [--exact] [--mid-round] [--dot FILE]`: the compiled chain for
// PRISM and Graphviz. The same chain `mrsc analyze` solves; docs/exact-analysis.md shows the PRISM commands.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Export.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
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
  std::vector<std::string> sent;  // --sent: messages whose sending the moment chain labels
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

void file(nlohmann::ordered_json& files, const std::string& path, const char* kind, std::uint64_t bytes) {
  files.push_back(written_file<nlohmann::ordered_json>(path, kind, bytes));
}

template <class Scalar>
int write(const Model& m, const ExportOptions& opt, RunContext& ctx) {
  BuildOptions b;
  b.max_states = static_cast<std::uint64_t>(opt.max_states);
  b.lump = !opt.no_lumping;
  b.track_rules = opt.mid_round;  // the moment chain needs the task states each round passes through
  b.stop = ctx.stop();
  for (const std::string& c : opt.sent) {
    auto id = m.controller->messages.find(c);
    if (!id) {
      std::string known;
      for (int k = 0; k < m.controller->messages.size() && k < 12; ++k) known += (k ? ", " : "") + m.controller->messages.name(k);
      throw InputError("--sent " + c + ": not a message of the controller" + (known.empty() ? std::string(" (it has no messages)") : " (its messages: " + known + ")"));
    }
    if (std::find(b.track_sent.begin(), b.track_sent.end(), *id) == b.track_sent.end()) b.track_sent.push_back(*id);
  }
  AbsorbingChain<Scalar> chain = build_chain<Scalar>(m, b);
  ctx.computed();
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  std::string text;
  if (!opt.dot.empty()) {
    file(files, opt.dot, "dot", write_dot(m, chain, opt.dot));
    text += "wrote " + opt.dot + " (" + std::to_string(chain.size()) + " transient states)\n";
  }
  const std::string exact = opt.exact ? " -exact" : "";
  if (!opt.prism.empty() && !opt.mid_round) {
    PrismFiles f = write_prism(m, chain, opt.prism);
    file(files, f.tra, "prism-transitions", f.tra_bytes);
    file(files, f.lab, "prism-labels", f.lab_bytes);
    file(files, f.sta, "prism-states", f.sta_bytes);
    text += "wrote " + f.tra + ", " + f.lab + ", " + f.sta + " (" + std::to_string(f.states) + " states, " +
            std::to_string(f.transitions) + " transitions; state " + std::to_string(chain.size()) + " is success, " +
            std::to_string(chain.size() + 1) + " is failure)\n" + "check with: prism -importtrans " + f.tra +
            " -importlabels " + f.lab + " -dtmc" + exact + " -pf 'P=? [ F \"success\" ]'\n";
  } else if (!opt.prism.empty()) {
    MomentChain<Scalar> mc = build_moment_chain(chain);
    PrismFiles f = write_prism_moments(m, chain, mc, opt.prism);
    file(files, f.tra, "prism-transitions", f.tra_bytes);
    file(files, f.lab, "prism-labels", f.lab_bytes);
    file(files, f.sta, "prism-states", f.sta_bytes);
    file(files, f.srew, "prism-state-rewards", f.srew_bytes);
    text += "wrote " + f.tra + ", " + f.lab + ", " + f.sta + ", " + f.srew + " (" + std::to_string(f.states) + " states, " +
            std::to_string(f.transitions) + " transitions; one round is " + std::to_string(f.steps_per_round) +
            " steps: mrsc's F<=K is PRISM's F<=" + std::to_string(f.steps_per_round) + "*K)\n" +
            "check with: prism -importtrans " + f.tra + " -importlabels " + f.lab + " -importstates " + f.sta +
            " -importstaterewards " + f.srew + " -dtmc" + exact + " -pf 'P=? [ F \"success\" ]'\n";
  }
  if (opt.json) {
    nlohmann::ordered_json j;
    j["model"] = opt.model;
    j["robots"] = m.robots;
    j["states"] = chain.size();
    j["transitions"] = chain.transition_count();
    j["lumped"] = !chain.representative.empty();
    j["exact"] = opt.exact;
    j["mid_round"] = opt.mid_round;
    j["files"] = files;
    std::cout << json_text(j) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

int run_export(const ExportOptions& opt) {
  if (opt.prism.empty() && opt.dot.empty()) throw InputError("nothing to export: give --prism PREFIX and/or --dot FILE");
  if (opt.prism.empty() && (opt.exact || opt.mid_round)) throw InputError("--exact and --mid-round shape the --prism files: give --prism PREFIX");
  if (!opt.sent.empty() && !opt.mid_round) throw InputError("--sent labels the moments of the moment chain: give --mid-round too");
  RunContext ctx(*opt.run, "export", opt.json);
  LoadedModel r = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes());
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  if (!opt.exact) return write<double>(m, opt, ctx);
  require_exact_distributions(m);
  return write<mpq_class>(m, opt, ctx);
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
  cmd->add_option("--dot", opt->dot, "Write a Graphviz picture of a small chain");
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building the chain beyond this many states (exit 3)");
  cmd->add_flag("--no-lumping", opt->no_lumping, "One chain state per count vector over every internal state, none counted together");
  cmd->add_flag("--json", opt->json, "Print what was written (paths, kinds, bytes) and the chain's size as one JSON object");
  add_run_options(cmd, opt->run, true);
  cmd->callback([&run, opt] { run = [opt] { return run_export(*opt); }; });
}

}  // namespace mrsc::cli
