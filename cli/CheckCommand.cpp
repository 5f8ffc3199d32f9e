// `mrsc check MODEL`: validates a model file, summarises it (Section 3 terms) and runs the design
// checks of docs/checks.md. Exit 0, or 1 with an error-level finding; invalid input exits 2.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"
#include "mrsc/verifier/checks/PopulationChecks.hpp"

#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/Observability.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace mrsc::cli {
namespace {

std::uint64_t co_unlumped_max_states() { return ControllerCheckOptions{}.unlumped_max_states; }
std::uint64_t co_unlumped_max_transitions() { return ControllerCheckOptions{}.unlumped_max_transitions; }

struct CheckArgs {
  std::string model;
  bool json = false;
  std::optional<long long> robots;
  long long max_states = 10'000'000;
  bool no_chain = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

// What the text report lists of a long list (states, findings of one code) before it counts the rest.
constexpr std::size_t kMaxListed = 20;

void print_finding(const Finding& f) {
  std::cout << "  " << severity_name(f.severity) << " [" << f.code << "] " << f.message << "\n";
  if (f.loc.known()) std::cout << "      at " << f.loc.str() << "\n";
  if (!f.witness.empty()) {
    std::cout << "      witness, one round per step (probability of that round's move):\n";
    for (std::size_t i = 0; i < f.witness.size(); ++i) {
      std::cout << "        round " << i << "  " << f.witness[i].state;
      if (i > 0) std::cout << "   p = " << fixed(f.witness[i].probability, 6);
      std::cout << "\n";
    }
  }
}

int run_check(const CheckArgs& opt) {
  RunContext ctx(*opt.run, "check", opt.json);
  // The checks are the facade's (api/Facade.hpp); this prints its report.
  CheckRequest request;
  request.robots = opt.robots;
  request.max_states = static_cast<std::uint64_t>(opt.max_states);
  request.no_chain = opt.no_chain;
  request.stop = ctx.stop();
  const CheckReport rep = check(load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters()), request);
  const LoadedModel& r = rep.model;
  const Model& m = r.model;
  int nonterminal = 0;
  for (StateId s = 0; s < m.state_count(); ++s) nonterminal += m.task.is_terminal(s) ? 0 : 1;
  const std::string& cls = rep.controller_class;
  const ObservabilityReport& obs = rep.observability;
  const std::vector<Finding>& findings = rep.findings;
  const std::optional<ControllerReport>& ctl = rep.controller;
  const int errors = rep.errors;
  const int exit_code = errors > 0 ? 1 : 0;
  ctx.computed();

  if (opt.json) {
    std::cout << to_json(rep) << "\n";
    return exit_code;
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

  std::cout << "\nObservability (Section 4.2.4.2)\n";
  // A person reads a screenful: the first kMaxListed states, then a count (--json lists them all).
  const std::vector<StateId> listed(obs.states.begin(), obs.states.begin() + static_cast<long>(std::min(obs.states.size(), kMaxListed)));
  std::size_t width = 5;
  for (StateId s : listed) width = std::max(width, m.state_name(s).size());
  for (StateId s : listed) {
    std::string name = m.state_name(s);
    std::cout << "  " << name << std::string(width - name.size() + 2, ' ') << "observes " << obs_set_text(m, obs.observation_set[z(s)])
              << "\n" << std::string(width + 4, ' ') << "unique   " << obs_set_text(m, obs.unique[z(s)]) << "  (X_c)\n";
  }
  if (obs.states.size() > listed.size())
    std::cout << "  ... and " << obs.states.size() - listed.size() << " more states (--json lists them all)\n";
  if (obs.closest)
    std::cout << "  least observable pair: " << m.state_name(obs.closest->a) << " and " << m.state_name(obs.closest->b)
              << ", total-variation distance " << exact_text(obs.closest->exact) << "\n";

  if (ctl) {
    std::cout << "\nController checks (Sections 3.5, 4.2.2.3, 4.2.3.3)\n";
    std::cout << "  class         " << ctl->derived.str();
    if (ctl->declared) std::cout << (*ctl->declared == ctl->derived ? " (as declared)" : " (declared " + ctl->declared->str() + ")");
    std::cout << "\n";
    if (ctl->chain.built)
      std::cout << "  exact chain   " << ctl->chain.states << " states, " << ctl->chain.transitions << " transitions, "
                << ctl->chain.closed_classes << (ctl->chain.closed_classes == 1 ? " closed class (" : " closed classes (") << m.robots << (m.robots == 1 ? " robot" : " robots")
                << (ctl->chain.lumped ? "; lumped: counted per internal state it has more than " + std::to_string(co_unlumped_max_states()) + " states or " + std::to_string(co_unlumped_max_transitions()) + " transitions" : "") << ")\n";
    else
      std::cout << "  exact chain   not built: " << ctl->chain.skipped << "\n";
    std::cout << "  harmless perceptual aliasing: " << ctl->aliasing.harmless
              << " (an observation seen in two task states with no wrong action)\n";
  }

  std::cout << "\nFindings: " << errors << " error" << (errors == 1 ? "" : "s") << ", " << count_severity(findings, Severity::Warning)
            << " warning" << (count_severity(findings, Severity::Warning) == 1 ? "" : "s") << ", "
            << count_severity(findings, Severity::Note) << " note" << (count_severity(findings, Severity::Note) == 1 ? "" : "s") << "\n";
  Severity last = Severity::Note;
  bool first = true;
  std::map<std::string, std::size_t> per_code;  // printed so far, by code
  for (const Finding& f : findings) {
    if (++per_code[f.code] > kMaxListed) continue;
    if (first || f.severity != last) std::cout << "\n";
    first = false;
    last = f.severity;
    print_finding(f);
  }
  for (const auto& [code, n] : per_code)
    if (n > kMaxListed) std::cout << "  ... and " << n - kMaxListed << " more [" << code << "] findings (--json lists them all)\n";
  return exit_code;
}

}  // namespace

void register_check(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a model file, summarise it and run the design checks (docs/checks.md)");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_flag("--json", opt->json, "Print the summary and the findings as one JSON object");
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Skip the chain-based checks beyond this many chain states");
  cmd->add_flag("--no-chain", opt->no_chain, "Do not build the exact chain (static checks only)");
  add_run_options(cmd, opt->run, true);
  add_param_option(cmd, opt->run);
  cmd->callback([&run, opt] { run = [opt] { return run_check(*opt); }; });
}

}  // namespace mrsc::cli
