// The Monte Carlo options shared by `mrsc simulate` and `mrsc crosscheck`: registered on a
// subcommand as text, then parsed and checked in one place, so both accept and refuse the same.
#pragma once

#include "mrsc/montecarlo/Simulate.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace mrsc::cli {

// Every numeric option is read as text so that a bad value gets a message naming the option.
struct SimulationArgs {
  std::optional<std::string> trials, precision, stop, confidence, interval, seed, threads, robots, max_rounds;
};

// Adds --trials, --precision, --stop, --confidence, --interval, --seed, --threads, --robots, --max-rounds.
void add_simulation_options(CLI::App* cmd, const std::shared_ptr<SimulationArgs>& args);

// The options as the engine takes them; throws InputError naming the option for a bad value.
mc::SimulationOptions to_simulation_options(const SimulationArgs& args);

// The progress line of a Monte Carlo run: "simulate: 1200/10000 trials, 950 trials/s, P(success) ...".
std::string simulation_progress_text(const mc::SimulationProgress& p, const mc::SimulationOptions& o);

// --robots, checked, or nullopt.
std::optional<long long> robots_option(const SimulationArgs& args);

}  // namespace mrsc::cli
