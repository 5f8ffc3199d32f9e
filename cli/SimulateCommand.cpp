// `mrsc simulate MODEL`: Monte Carlo estimates of P(success), P(failure), rounds and reach, with
// confidence intervals (the dissertation's Fig. 4.2 over docs/semantics.md; lib/montecarlo).
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"
#include "SimulationArgs.hpp"

#include "model/Errors.hpp"
#include "montecarlo/Simulate.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace mrsc::cli {
namespace {

struct SimulateArgs {
  std::string model;
  std::shared_ptr<SimulationArgs> options = std::make_shared<SimulationArgs>();
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

// A probability for the tables: six decimals, or three significant digits when that would show 0.
std::string probability_text(double p) {
  if (p == 0.0 || p >= 1e-4) return fixed(p);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", p);
  return buf;
}

std::string percent(double confidence) {
  std::ostringstream s;
  s << confidence * 100.0;
  return s.str() + "%";
}

std::string stop_description(const mc::SimulationResult& r) {
  if (r.interrupted) return "STOPPED before the planned trials: " + r.stopped_by;
  std::ostringstream s;
  switch (r.stop) {
    case mc::StopRule::Trials: return "the number of trials given by --trials";
    case mc::StopRule::Hoeffding:
      s << "n >= ln(2/delta)/(2 E^2) with E = " << r.precision << ", delta = " << 1.0 - r.confidence
        << " (Hoeffding): P(|estimate - p| >= E) <= delta for each of P(success), P(failure)";
      return s.str();
    case mc::StopRule::Paper:
      s << "the dissertation's rule: stopped when the estimate changed by less than " << r.precision << " between checks "
        << mc::kPaperBatch << " trials apart; NO coverage guarantee";
      return s.str();
  }
  return "";
}

nlohmann::ordered_json interval_json(const mc::ProportionInterval& ci) {
  return {{"estimate", ci.estimate},
          {"low", ci.low},
          {"high", ci.high},
          {"confidence", ci.confidence},
          {"method", std::string(mc::method_name(ci.method))}};
}

void print_json(const std::string& path, const ReadResult& read, const mc::SimulationResult& r) {
  const Model& m = read.model;
  nlohmann::ordered_json j;
  j["model"] = path;
  j["name"] = m.name;
  j["robots"] = r.robots;
  j["trials"] = r.trials;
  j["seed"] = r.seed;
  j["threads"] = r.threads;
  j["max_rounds"] = r.max_rounds;
  nlohmann::ordered_json stop = {{"rule", std::string(mc::stop_rule_name(r.stop))}};
  if (r.stop != mc::StopRule::Trials) stop["precision"] = r.precision;
  stop["guarantee"] = r.stop != mc::StopRule::Paper;
  stop["description"] = stop_description(r);
  j["stop"] = stop;
  j["successes"] = r.successes;
  j["failures"] = r.failures;
  j["timeouts"] = r.timeouts;
  j["stuck"] = r.stuck;
  j["p_success"] = interval_json(r.p_success);
  j["p_failure"] = interval_json(r.p_failure);
  j["p_timeout"] = interval_json(r.p_timeout);
  j["ended"] = r.rounds.count;
  j["mean_rounds"] = r.rounds.count ? nlohmann::ordered_json(r.rounds.mean) : nlohmann::ordered_json(nullptr);
  if (r.rounds.has_interval)
    j["mean_rounds_interval"] = {{"low", r.rounds.low},
                                 {"high", r.rounds.high},
                                 {"confidence", r.rounds.confidence},
                                 {"method", std::string(mc::kMeanIntervalMethod)}};
  else
    j["mean_rounds_interval"] = nullptr;
  nlohmann::ordered_json reach = nlohmann::ordered_json::object(), terminal = nlohmann::ordered_json::object();
  for (StateId s = 0; s < m.state_count(); ++s) {
    reach[m.state_name(s)] = r.reach_fraction(s);
    if (m.task.is_terminal(s)) terminal[m.state_name(s)] = r.terminal_fraction(s);
  }
  j["reach"] = reach;
  j["terminal"] = terminal;
  j["rounds_simulated"] = r.rounds_simulated;
  j["interrupted"] = r.interrupted;
  j["stopped_by"] = r.interrupted ? nlohmann::ordered_json(r.stopped_by) : nlohmann::ordered_json(nullptr);
  j["underflow"] = r.tiny_probability.has_value();
  j["underflow_source"] = r.tiny_probability ? nlohmann::ordered_json(r.tiny_probability->str()) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();  // as `mrsc check --json` gives them
  for (const auto& w : read.warnings) warnings.push_back({{"location", w.loc.str()}, {"message", w.message}});
  j["warnings"] = warnings;
  std::cout << json_text(j) << "\n";
}

// Rows of cells; column c is right-aligned when right[c].
void print_table(const std::vector<std::vector<std::string>>& rows, const std::vector<bool>& right) {
  std::vector<std::size_t> width;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], row[c].size());
    }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      const bool r = c < right.size() && right[c];
      line += (c ? "   " : "") + (r ? pad + row[c] : row[c] + (c + 1 < row.size() ? pad : ""));
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << "  " << line << "\n";
  }
}

void print_human(const std::string& path, const Model& m, const mc::SimulationResult& r) {
  const std::string level = percent(r.confidence);
  std::cout << path << (m.name.empty() ? "" : " \"" + m.name + "\"") << ": Monte Carlo simulation"
            << (r.interrupted ? " (INTERRUPTED: over the trials done before the stop)" : "") << "\n";
  print_table({{"robots", std::to_string(r.robots)},
               {"trials", std::to_string(r.trials)},
               {"stopped by", stop_description(r)},
               {"seed", std::to_string(r.seed)},
               {"threads", std::to_string(r.threads)},
               {"max rounds", std::to_string(r.max_rounds) + " (a trial not ended by then is a timeout)"}},
              {false, false});
  std::cout << "\n";
  auto row = [&](const char* name, std::uint64_t count, const mc::ProportionInterval& ci) {
    return std::vector<std::string>{name, std::to_string(count), probability_text(ci.estimate),
                                    "[" + probability_text(ci.low) + ", " + probability_text(ci.high) + "]"};
  };
  print_table({{"outcome", "trials", "estimate", level + " interval (" + std::string(mc::method_name(r.p_success.method)) + ")"},
               row("success", r.successes, r.p_success),
               row("failure", r.failures, r.p_failure),
               row("timeout", r.timeouts, r.p_timeout)},
              {false, true, true, false});
  if (r.stuck)
    std::cout << "  (" << r.stuck << " of the timeouts reached a state where no action can change the task state: they never end)\n";
  std::cout << "\n";
  if (r.rounds.count == 0) {
    std::cout << "  mean rounds to end: no trial ended\n";
  } else {
    std::cout << "  mean rounds to end   " << fixed(r.rounds.mean);
    if (r.rounds.has_interval)
      std::cout << "   " << level << " interval [" << fixed(r.rounds.low) << ", " << fixed(r.rounds.high) << "]";
    std::cout << "\n  (over the " << r.rounds.count << " trials that ended; " << mc::kMeanIntervalMethod << ")\n";
  }
  std::cout << "\n";
  std::vector<std::vector<std::string>> states{{"task state", "reached", "ended here"}};
  for (StateId s = 0; s < m.state_count(); ++s)
    states.push_back({m.state_name(s), probability_text(r.reach_fraction(s)),
                      m.task.is_terminal(s) ? probability_text(r.terminal_fraction(s)) : ""});
  print_table(states, {false, true, true});
  std::cout << "  (fraction of all trials: 'reached' counts states passed through within a round, the start\n"
               "   and the terminal state; 'ended here' is the terminal state of successful trials)\n";
}

// The stderr notes of a run: a probability Monte Carlo reads as 0, threads clamped, a stop.
void warn(const mc::SimulationOptions& options, const mc::SimulationResult& r, bool quiet) {
  if (r.tiny_probability)
    std::cerr << "warning: " << r.tiny_probability->str()
              << ": the trials draw with doubles, where it is 0 or loses digits, so the estimates may be wrong "
                 "(mrsc analyze --solver rational keeps it exactly)\n";
  if (!quiet && options.threads > r.threads)
    std::cerr << "note: --threads " << options.threads << " lowered to " << r.threads << " (at most " << mc::max_threads()
              << ", 4 per hardware thread, or what the system allowed)\n";
  if (r.interrupted) std::cerr << "error: " << r.stopped_by << "\n";
}

int run_simulate(const SimulateArgs& args) {
  mc::SimulationOptions options = to_simulation_options(*args.options);  // before reading the model: bad options fail fast
  RunContext ctx(*args.run, "simulate", args.json);
  // With --json the model's warnings go into the object, as with `mrsc check --json`.
  ReadResult read = load_model(args.model, ctx.quiet() || args.json, ctx.max_input_bytes());
  Model& model = read.model;
  apply_robots(model, robots_option(*args.options));
  require_controller(model);

  options.progress = [&](const mc::SimulationProgress& p) {
    if (p.seconds >= 1.0 && p.trials_done > 0) ctx.progress().show("mrsc " + simulation_progress_text(p, options));
  };
  options.stop_condition = ctx.stop();
  const mc::SimulationResult result = mc::simulate(model, options);
  ctx.computed();
  warn(options, result, ctx.quiet());
  if (args.json)
    print_json(args.model, read, result);
  else
    print_human(args.model, model, result);
  // Interrupted: the estimate over the trials done is printed, and the exit code says it is partial.
  if (result.interrupted) return result.interrupted_by_signal ? 130 : 3;
  return 0;
}

}  // namespace

void register_simulate(CLI::App& app, Runner& run) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Estimate P(success), P(failure), rounds and reach by Monte Carlo trials (Fig. 4.2), with intervals");
  cmd->add_option("model", args->model, "Model file (mrsc/1 YAML)")->required();
  add_simulation_options(cmd, args->options);
  add_run_options(cmd, args->run, true);
  cmd->add_flag("--json", args->json, "Print the results as one JSON object (model warnings included in it)");
  cmd->callback([&run, args] { run = [args] { return run_simulate(*args); }; });
}

}  // namespace mrsc::cli
