// The output of a Monte Carlo run (cli/SimulationReport.hpp): the text tables and the --json
// object of `mrsc simulate`, and the notes on stderr, from the counts and a summary of the model.
#include "SimulationReport.hpp"

#include "Output.hpp"

#include "mrsc/api/Json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace mrsc::cli {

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

}  // namespace

void print_simulation_json(const ModelSummary& m, const mc::SimulationResult& r) { std::cout << json_text(simulation_json(m, r)) << "\n"; }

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
