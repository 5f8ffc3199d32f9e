// What the checks tests share: the example models of examples/ with an optional robot count, ids
// by name, and the findings of one code. Header-only: each test file includes it.
#pragma once

#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/checks/Finding.hpp"

#include <string>
#include <vector>

namespace mrsc::test {

inline Model example_model(const std::string& relative, int robots = 0) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/" + relative).model;
  if (robots > 0) m.robots = robots;
  return m;
}

inline StateId state(const Model& m, const char* name) { return *m.world.states.find(name); }
inline ObsId obs(const Model& m, const char* name) { return *m.world.observations.find(name); }
inline ActionId action(const Model& m, const char* name) { return *m.world.actions.find(name); }

inline std::vector<const Finding*> with_code(const std::vector<Finding>& fs, const std::string& code) {
  std::vector<const Finding*> out;
  for (const auto& f : fs)
    if (f.code == code) out.push_back(&f);
  return out;
}

}  // namespace mrsc::test
