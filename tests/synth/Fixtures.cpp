// The synthesis tests' models (tests/synth/Fixtures.hpp): the aliasing world with triggers, read from
// YAML by the model reader, and the repository's example files by path.
#include "synth/Fixtures.hpp"

#include "mrsc/parse/ModelReader.hpp"

namespace mrsc::test {

Model aliasing_world(int robots) {
  const std::string yaml = R"(format: mrsc/1
name: "Aliasing example, world and task with triggers"
robots: )" + std::to_string(robots) + R"(
world:
  unlisted: fail
  states:
    S0:
      observe: {"<y>": 0.5, "<x>": 0.5}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<b>": {S2: 1}
  actions:
    "<a>": {trigger: "<y>"}
    "<b>": {trigger: "<x>"}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
)";
  return read_model_string(yaml, "aliasing-world").model;
}

std::string example_path(const std::string& relative_path) { return std::string(MRSC_SOURCE_DIR) + "/" + relative_path; }

Model example(const std::string& relative_path) { return read_model_file(example_path(relative_path)).model; }

}  // namespace mrsc::test
