// The output of a Monte Carlo run, shared by `mrsc simulate` and `mrsc merge`: what it needs of the
// model is a summary a part file can carry, so that merge prints exactly what the single run prints.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrsc::cli {

struct ModelSummary {
  std::string path;                // as given on the command line
  std::string name;
  std::vector<std::string> states;  // by StateId
  std::vector<bool> terminal;       // by StateId
  std::vector<std::pair<std::string, std::string>> warnings;  // (location, message) of the reader's warnings
  std::optional<std::string> tiny_probability;                // TinyProbability::str() of the first one
  int state_count() const { return static_cast<int>(states.size()); }
};

ModelSummary summarize_model(const std::string& path, const ReadResult& read);

void print_simulation_text(const ModelSummary& model, const mc::SimulationResult& r);
void print_simulation_json(const ModelSummary& model, const mc::SimulationResult& r);
// The stderr notes: a probability Monte Carlo reads as 0, threads clamped (unless quiet), a stop.
void print_simulation_notes(const ModelSummary& model, const mc::SimulationOptions& options, const mc::SimulationResult& r,
                            bool quiet);

}  // namespace mrsc::cli
