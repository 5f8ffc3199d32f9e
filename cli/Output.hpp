// Shared by the subcommands: loading a model (warnings to stderr), the --robots override, number text.
// Keeps every command's treatment of these identical.
#pragma once

#include "parse/ModelReader.hpp"

#include <optional>
#include <string>

namespace mrsc::cli {

// Reads and validates the model; prints its warnings to stderr unless quiet. Throws InputError.
ReadResult load_model(const std::string& path, bool quiet = false);

// Applies --robots N (N >= 1) over the file's `robots`; throws InputError otherwise.
void apply_robots(Model& model, std::optional<long long> robots);

// A model given to simulate/analyze must have a controller; throws InputError naming the file.
const Controller& require_controller(const Model& model);

// Fixed-point text of a probability for tables ("0.250000").
std::string fixed(double x, int digits = 6);

}  // namespace mrsc::cli
