// The output of a Monte Carlo run, shared by `mrsc simulate` and `mrsc merge`: what it needs of the
// model is a summary a part file can carry, so that merge prints exactly what the single run prints.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/montecarlo/Simulate.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrsc::cli {

// ModelSummary, summarize_model and the JSON object are the facade's (api/Facade.hpp, api/Json.hpp).

void print_simulation_text(const ModelSummary& model, const mc::SimulationResult& r);
void print_simulation_json(const ModelSummary& model, const mc::SimulationResult& r);
// The stderr notes: a probability Monte Carlo reads as 0, threads clamped (unless quiet), a stop.
void print_simulation_notes(const ModelSummary& model, const mc::SimulationOptions& options, const mc::SimulationResult& r,
                            bool quiet);

}  // namespace mrsc::cli
