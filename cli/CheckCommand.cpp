// `mrsc check MODEL`: validates a model file and prints a short summary of it (Section 3 terms).
// Invalid input exits 2 with file:line:column; warnings go to stderr and keep exit 0.
#include "Commands.hpp"
#include "Output.hpp"

#include "model/ControllerClass.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace mrsc::cli {
namespace {

struct CheckOptions {
  std::string model;
  bool json = false;
};

int run_check(const CheckOptions& opt) {
  ReadResult r = load_model(opt.model, opt.json);
  const Model& m = r.model;
  int nonterminal = 0;
  for (StateId s = 0; s < m.state_count(); ++s) nonterminal += m.task.is_terminal(s) ? 0 : 1;
  std::size_t rules = 0;
  std::string cls = "none";
  if (m.controller) {
    rules = m.controller->istate.size() + m.controller->comm.size() + m.controller->act.size();
    cls = classify(*m.controller).str();
  }
  if (opt.json) {
    nlohmann::json j;
    j["model"] = opt.model;
    j["name"] = m.name;
    j["robots"] = m.robots;
    j["states"] = m.state_count();
    j["terminal_states"] = m.task.terminals.size();
    j["edges"] = m.task.edges.size();
    j["observations"] = m.world.observations.size();
    j["actions"] = m.world.actions.size();
    j["rules"] = rules;
    j["class"] = m.controller ? nlohmann::json(cls) : nlohmann::json(nullptr);
    j["declared_class"] = m.controller && m.controller->declared ? nlohmann::json(m.controller->declared->str()) : nlohmann::json(nullptr);
    nlohmann::json warnings = nlohmann::json::array();
    for (const auto& w : r.warnings) warnings.push_back({{"location", w.loc.str()}, {"message", w.message}});
    j["warnings"] = warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << opt.model << ": valid mrsc/1 model" << (m.name.empty() ? "" : " \"" + m.name + "\"") << "\n";
  std::cout << "  robots        " << m.robots << "\n";
  std::cout << "  task states   " << m.state_count() << " (" << nonterminal << " non-terminal, " << m.task.terminals.size() << " terminal)\n";
  std::cout << "  task edges    " << m.task.edges.size() << "\n";
  std::cout << "  observations  " << m.world.observations.size() << "\n";
  std::cout << "  actions       " << m.world.actions.size() << "\n";
  if (m.controller) {
    const Controller& c = *m.controller;
    std::cout << "  controller    " << cls << " (" << c.istate.size() << " IState, " << c.comm.size() << " Comm, " << c.act.size()
              << " Act rules; " << c.istates.size() << " internal states, " << c.messages.size() << " messages)\n";
    if (c.declared) std::cout << "  declared      " << c.declared->str() << (classify(c) == *c.declared ? "" : "  (does not match the rules)") << "\n";
  } else {
    std::cout << "  controller    none\n";
  }
  if (!r.warnings.empty()) std::cout << "  warnings      " << r.warnings.size() << " (on stderr)\n";
  return 0;
}

}  // namespace

void register_check(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a model file and summarise it");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_flag("--json", opt->json, "Print the summary as one JSON object");
  cmd->callback([&run, opt] { run = [opt] { return run_check(*opt); }; });
}

}  // namespace mrsc::cli
