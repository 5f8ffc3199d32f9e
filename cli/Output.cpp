// Implementation of the helpers every subcommand shares (cli/Output.hpp).
#include "Output.hpp"

#include "model/Errors.hpp"

#include <cstdio>
#include <iostream>

namespace mrsc::cli {

ReadResult load_model(const std::string& path, bool quiet) {
  ReadResult r = read_model_file(path);
  if (!quiet)
    for (const auto& w : r.warnings) std::cerr << w.str() << "\n";
  return r;
}

void apply_robots(Model& model, std::optional<long long> robots) {
  if (!robots) return;
  if (*robots < 1 || *robots > 1000000)
    throw InputError("--robots must be an integer between 1 and 1000000, got " + std::to_string(*robots));
  model.robots = static_cast<int>(*robots);
}

const Controller& require_controller(const Model& model) {
  if (!model.controller)
    throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller (add a `controller:` section, or use `mrsc synth`)");
  return *model.controller;
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace mrsc::cli
