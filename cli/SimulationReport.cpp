// The output of a Monte Carlo run (cli/SimulationReport.hpp): the text tables and the --json
// object of `mrsc simulate`, and the notes on stderr, from the counts and a summary of the model.
#include "SimulationReport.hpp"

#include "Output.hpp"

#include "mrsc/model/Underflow.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace mrsc::cli {

ModelSummary summarize_model(const std::string& path, const ReadResult& read) {
  ModelSummary s;
  s.path = path;
  s.name = read.model.name;
  for (StateId u = 0; u < read.model.state_count(); ++u) {
    s.states.push_back(read.model.state_name(u));
    s.terminal.push_back(read.model.task.is_terminal(u));
  }
  for (const auto& w : read.warnings) s.warnings.emplace_back(w.loc.str(), w.message);
  if (auto tiny = first_tiny_probability(read.model)) s.tiny_probability = tiny->str();
  return s;
}

namespace {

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

}  // namespace

void print_simulation_json(const ModelSummary& m, const mc::SimulationResult& r) {
  nlohmann::ordered_json j;
  j["model"] = m.path;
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
    reach[m.states[static_cast<std::size_t>(s)]] = r.reach_fraction(s);
    if (m.terminal[static_cast<std::size_t>(s)]) terminal[m.states[static_cast<std::size_t>(s)]] = r.terminal_fraction(s);
  }
  j["reach"] = reach;
  j["terminal"] = terminal;
  j["rounds_simulated"] = r.rounds_simulated;
  j["interrupted"] = r.interrupted;
  j["stopped_by"] = r.interrupted ? nlohmann::ordered_json(r.stopped_by) : nlohmann::ordered_json(nullptr);
  j["underflow"] = m.tiny_probability.has_value();
  j["underflow_source"] = m.tiny_probability ? nlohmann::ordered_json(*m.tiny_probability) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();  // as `mrsc check --json` gives them
  for (const auto& [location, message] : m.warnings) warnings.push_back({{"location", location}, {"message", message}});
  j["warnings"] = warnings;
  std::cout << json_text(j) << "\n";
}

namespace {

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

}  // namespace

void print_simulation_text(const ModelSummary& m, const mc::SimulationResult& r) {
  const std::string level = percent(r.confidence);
  std::cout << m.path << (m.name.empty() ? "" : " \"" + m.name + "\"") << ": Monte Carlo simulation"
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
  for (StateId s = 0; s < m.state_count(); ++s) {
    const auto i = static_cast<std::size_t>(s);
    states.push_back({m.states[i], probability_text(r.reach_fraction(s)), m.terminal[i] ? probability_text(r.terminal_fraction(s)) : ""});
  }
  print_table(states, {false, true, true});
  std::cout << "  (fraction of all trials: 'reached' counts states passed through within a round, the start\n"
               "   and the terminal state; 'ended here' is the terminal state of successful trials)\n";
}

void print_simulation_notes(const ModelSummary& m, const mc::SimulationOptions& options, const mc::SimulationResult& r, bool quiet) {
  if (m.tiny_probability)
    std::cerr << "warning: " << *m.tiny_probability
              << ": the trials draw with doubles, where it is 0 or loses digits, so the estimates may be wrong "
                 "(mrsc analyze --solver rational keeps it exactly)\n";
  if (!quiet && options.threads > r.threads)
    std::cerr << "note: --threads " << options.threads << " lowered to " << r.threads << " (at most " << mc::max_threads()
              << ", 4 per hardware thread, or what the system allowed)\n";
  if (r.interrupted) std::cerr << "error: " << r.stopped_by << "\n";
}

}  // namespace mrsc::cli
