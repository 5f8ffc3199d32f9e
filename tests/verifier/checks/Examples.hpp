// Loading the example models of examples/ for the checks tests, with an optional robot count.
// Header-only: each test file includes it.
#pragma once

#include "parse/ModelReader.hpp"

#include <string>

namespace mrsc::test {

inline Model example_model(const std::string& relative, int robots = 0) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/" + relative).model;
  if (robots > 0) m.robots = robots;
  return m;
}

}  // namespace mrsc::test
