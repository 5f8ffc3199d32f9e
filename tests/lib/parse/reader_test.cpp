// What the reader accepts and how it resolves it: both rule notations mean the same, names are
// normalised, warnings are given, and the writer's output reads back to the same model.
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace mrsc;

namespace {

std::string example(const char* name) { return std::string(MRSC_SOURCE_DIR) + "/examples/" + name; }

const char* kHeader = R"yaml(format: mrsc/1
robots: 3
world:
  states:
    S0:
      observe: {"<y>": 1/2, "<x  with   space>": 0.25, x: 0.25}
      act: {"<a>": {S1: 1}}
    S1:
      observe: {"<x  with   space>": 1}
      act: {"<b>": {S2: 1}}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
)yaml";

// Everything that defines the model's meaning, by name, for comparing two models.
std::string meaning(const Model& m) {
  Model copy = m;
  copy.file.clear();
  return write_model_yaml(copy);
}

}  // namespace

TEST_CASE("paper notation and structured rules read to the same rules", "[reader]") {
  std::string paper = std::string(kHeader) + R"yaml(controller:
  initial: m0
  istate: ["IState(*, <y>, m1) = 0.5"]
  comm: ["Comm(x, c0)"]
  act: ["Act(<x with space>, m1, {c1, c0}, <b>) = 1/3"]
)yaml";
  std::string structured = std::string(kHeader) + R"yaml(controller:
  istate: [{in: "*", on: "<y>", to: m1, p: 0.5}]
  comm: [{on: x, send: c0}]
  act: [{on: "<x with space>", in: m1, needs: [c1, c0], do: "<b>", p: 1/3}]
)yaml";
  Model a = read_model_string(paper, "a").model;
  Model b = read_model_string(structured, "b").model;
  CHECK(meaning(a) == meaning(b));
  const ActRule& r = a.controller->act.at(0);
  CHECK(a.obs_name(r.on) == "<x with space>");  // whitespace runs inside <...> collapse
  CHECK(r.needs.size() == 2);
  CHECK(r.p.exact() == mpq_class(1, 3));
  CHECK(a.controller->istate.at(0).in == kAnyIState);
  CHECK(a.controller->istates.name(a.controller->initial) == "m0");
  CHECK(rule_text(a, r) == "Act(<x with space>, m1, {c0, c1}, <b>) = 1/3");
}

TEST_CASE("yes, no, off and on are names, never booleans", "[reader]") {
  std::string text = R"yaml(format: mrsc/1
robots: 1
world:
  states:
    off:
      observe: {yes: 0.5, no: 0.5}
      act: {on: {true: 1}}
task:
  start: off
  terminal: [true]
  edges: [[off, true]]
controller:
  act: ["Act(yes, *, {}, on)"]
)yaml";
  Model m = read_model_string(text, "t").model;
  CHECK(m.state_name(m.task.start) == "off");
  CHECK(m.obs_name(m.controller->act[0].on) == "yes");
  CHECK(m.state_name(m.task.terminals[0]) == "true");
}

TEST_CASE("the example models read, and write back to the same model", "[reader][writer]") {
  for (const char* name : {"aliasing/stateless.yaml", "aliasing/internal-state.yaml", "aliasing/communication.yaml"}) {
    INFO(name);
    ReadResult r = read_model_file(example(name));
    CHECK(r.warnings.empty());
    std::string written = write_model_yaml(r.model);
    Model again = read_model_string(written, "written").model;
    CHECK(meaning(again) == meaning(r.model));
  }
}

TEST_CASE("the reader warns about rules that can never fire and a declared class that does not match", "[reader]") {
  std::string text = std::string(kHeader) + R"yaml(controller:
  class: DAct-NoIS-NoComm
  istate: ["IState(m0, <never>, m1)"]
  act: ["Act(<y>, *, {c9}, <a>)", "Act(<x with space>, *, {}, <unknown action>)"]
)yaml";
  ReadResult r = read_model_string(text, "w.yaml");
  std::string all;
  for (const auto& w : r.warnings) all += w.str() + "\n";
  INFO(all);
  CHECK(all.find("IState rule 1 (IState(m0, <never>, m1) = 1) can never fire: observation <never> never occurs") != std::string::npos);
  CHECK(all.find("needs message c9, which no Comm rule sends") != std::string::npos);
  CHECK(all.find("action <unknown action> is not listed in any state, so it follows world.unlisted (fail)") != std::string::npos);
  CHECK(all.find("controller.class says DAct-NoIS-NoComm but the rules make it DAct-IS-Comm") != std::string::npos);
  CHECK(all.find("w.yaml:") == 0);
}

TEST_CASE("a missing file and a directory are input errors", "[reader]") {
  CHECK_THROWS_WITH(read_model_file("/nonexistent/model.yaml"), Catch::Contains("cannot open the file: No such file or directory"));
  CHECK_THROWS_WITH(read_model_file(std::filesystem::temp_directory_path().string()), Catch::Contains("is a directory"));
}
