// The population-world part of the reader (docs/model-format.md, "Population worlds"): a valid world
// reads, and each mutation that makes exactly one thing wrong is refused with file:line:column.
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace mrsc;

namespace {

const std::string kValid = R"yaml(format: mrsc/1
robots: 10
world:
  kind: population
  roles: [Red, Yellow, Blue]
  view: {others: 3}
  observations:
    "<no yellow>": {self: Red, Yellow: "= 0%"}
    "<any>": {}
  actions:
    "<R_Yellow>": {switch: Yellow, p: 1/4}
task:
  states:
    A: {Red: 100%}
    B: {Red: 70%, Yellow: 30%}
  start: A
  terminal: [B]
  edges: [[A, B]]
controller:
  act:
    - "Act(<no yellow>, *, {}, <R_Yellow>)"
)yaml";

std::string with(const std::string& from, const std::string& to) {
  std::string t = kValid;
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  t.replace(at, from.size(), to);
  return t;
}

// The error text of reading (and building the world of) a model, or "" when it is accepted.
std::string error_of(const std::string& text) {
  try {
    Model m = read_model_string(text, "pop.yaml").model;
    make_world(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A valid population world is read with its roles, view, predicates, switches and targets", "[parse][population]") {
  const Model m = read_model_string(kValid, "pop.yaml").model;
  REQUIRE(m.population);
  CHECK(m.population->roles.size() == 3);
  CHECK(m.population->view_others == 3);
  CHECK_FALSE(m.population->view_self);
  CHECK(m.population->observations.size() == 2);
  CHECK(m.population->targets[1].share[0] == mpq_class(7, 10));
  CHECK(m.population->switches[0]->p.exact() == mpq_class(1, 4));
  CHECK(error_of(kValid).empty());
}

TEST_CASE("Each population mistake is refused at its line, saying what was expected", "[parse][population]") {
  struct Case {
    const char* from;
    const char* to;
    const char* where;
    const char* says;
  };
  const Case cases[] = {
      {"B: {Red: 70%, Yellow: 30%}", "B: {Red: 70%, Yellow: 20%}", "pop.yaml:15:8:", "sums to 90%, not 100%"},
      {"B: {Red: 70%, Yellow: 30%}", "B: {Red: 7, Yellow: 30%}", "pop.yaml:15:8:", "mixes shares"},
      {"B: {Red: 70%, Yellow: 30%}", "B: {Red: 7, Yellow: 2}", "pop.yaml:15:8:", "counts 9 robots, but the model has 10"},
      {"{self: Red, Yellow: \"= 0%\"}", "{self: Red, Green: \"= 0%\"}", "pop.yaml:8:32:", "unknown role 'Green'"},
      {"Yellow: \"= 0%\"", "Yellow: \"0%\"", "pop.yaml:8:40:", "must be a comparison"},
      {"Yellow: \"= 0%\"", "Yellow: \"= 120%\"", "pop.yaml:8:40:", "between 0% and 100%"},
      {"view: {others: 3}", "view: {others: 12}", "pop.yaml:6:9:", "only 9 others"},
      {"view: {others: 3}", "view: {others: 0}", "pop.yaml:6:9:", "sees no robot at all"},
      {"B: {Red: 70%, Yellow: 30%}", "B: {Red: 75%, Yellow: 25%}", "pop.yaml:15:8:", "not a whole number"},
      {"{switch: Yellow, p: 1/4}", "{switch: Orange, p: 1/4}", "pop.yaml:11:28:", "unknown role 'Orange'"},
      {"roles: [Red, Yellow, Blue]", "roles: [Red, Yellow, Red]", "pop.yaml:5:24:", "listed twice"},
      {"    \"<R_Yellow>\": {switch: Yellow, p: 1/4}", "    \"<R_Blue>\": {switch: Blue}", "pop.yaml:21:7:", "does action <R_Yellow>, which world.actions does not declare"},
      {"  kind: population", "  kind: crowd", "pop.yaml:4:9:", "world.kind must be 'task-graph'"},
      {"  view: {others: 3}", "  view: {others: 3}\n  unlisted: fail", "pop.yaml:7:3:", "unknown key 'unlisted'"},
  };
  for (const auto& c : cases) {
    INFO(c.from << " -> " << c.to);
    const std::string e = error_of(with(c.from, c.to));
    CHECK_THAT(e, Catch::Contains(c.where) && Catch::Contains(c.says));
  }
}
