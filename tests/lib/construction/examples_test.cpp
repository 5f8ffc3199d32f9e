// The examples of examples/construction: the model files are what the front end generates, and the
// transcribed controllers of Tables 5.1-5.4 and 5.6-5.9 fit the geometry (docs/construction.md).
#include "TestLayouts.hpp"

#include "mrsc/construction/ModelFile.hpp"
#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace mrsc;
using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

const char* const kControllers[] = {"dact-nois-nocomm", "dact-is-nocomm", "dact-nois-comm", "pact-nois-nocomm"};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> shown(const Grid& g) {
  std::set<std::string> out;
  for (const auto& s : sites(g)) out.insert(s.observation.name());
  return out;
}

// The states of a layout whose (true) sites include x.
std::set<std::string> states_showing(const Layout& l, const std::string& x) {
  std::set<std::string> out;
  for (const auto& s : l.states)
    if (!l.is_terminal(l.find_state(s.name).value()) && shown(s.grid).count(x)) out.insert(s.name);
  return out;
}

// The states from which an edge is made by this action.
std::set<std::string> states_where_correct(const Layout& l, const std::string& action) {
  std::set<std::string> out;
  for (const auto& e : l.edges)
    if (e.action.name() == action) out.insert(l.states[static_cast<std::size_t>(e.from)].name);
  return out;
}

Model controller_model(const std::string& task, const std::string& c) {
  return read_model_file(example_path(task + "-" + c + ".yaml")).model;
}

}  // namespace

TEST_CASE("The example model files are exactly what the front end generates from the layouts") {
  for (const char* task : {"task1", "task2"}) {
    const std::string layout_name = std::string(task) + ".yaml";
    const Layout l = read_layout_file(example_path(layout_name));
    INFO(task);
    CHECK(slurp(example_path(std::string(task) + "-world.yaml")) == model_file(l, {}, layout_name).text);
    for (const char* c : kControllers) {
      const std::string rel = "controllers/" + std::string(task) + "-" + c + ".yaml";
      ControllerText ct = read_controller_file(example_path(rel));
      ct.file = rel;  // the header names it as regenerate.sh does, relative to the folder
      const ModelFile f = model_file(l, {}, layout_name, ct);
      INFO(c);
      CHECK(slurp(example_path(std::string(task) + "-" + c + ".yaml")) == f.text);
      CHECK(f.warnings.empty());
    }
  }
}

TEST_CASE("Every example model file is valid and has the class of its table") {
  const std::map<std::string, std::string> cls = {{"dact-nois-nocomm", "DAct-NoIS-NoComm"},
                                                  {"dact-is-nocomm", "DAct-IS-NoComm"},
                                                  {"dact-nois-comm", "DAct-NoIS-Comm"},
                                                  {"pact-nois-nocomm", "PAct-NoIS-NoComm"}};
  for (const char* task : {"task1", "task2"}) {
    const ReadResult world = read_model_file(example_path(std::string(task) + "-world.yaml"));
    CHECK(world.warnings.empty());
    CHECK_FALSE(world.model.controller);
    for (const char* c : kControllers) {
      INFO(task << " " << c);
      const ReadResult r = read_model_file(example_path(std::string(task) + "-" + c + ".yaml"));
      CHECK(r.warnings.empty());
      REQUIRE(r.model.controller);
      CHECK(classify(*r.model.controller).str() == cls.at(c));
    }
  }
}

TEST_CASE("Every transcribed Act rule's observation occurs in a state where its action is correct") {
  for (const char* task : {"task1", "task2"}) {
    const Layout l = read_layout_file(example_path(std::string(task) + ".yaml"));
    for (const char* c : kControllers) {
      const Model m = controller_model(task, c);
      for (const auto& r : m.controller->act) {
        const std::string x = m.obs_name(r.on), a = m.action_name(r.action);
        INFO(task << " " << c << ": " << x << " -> " << a);
        std::set<std::string> both;
        for (const auto& s : states_where_correct(l, a))
          if (states_showing(l, x).count(s)) both.insert(s);
        CHECK_FALSE(both.empty());
      }
    }
  }
}

TEST_CASE("Table 5.1's rules fire wherever their observation shows, which is where the aliasing comes from") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  const Model m = controller_model("task1", "dact-nois-nocomm");
  REQUIRE(m.controller->act.size() == 10);
  // Rule k acts in state S(k) (the edges in order) ...
  for (std::size_t k = 0; k < m.controller->act.size(); ++k) {
    const auto& r = m.controller->act[k];
    CHECK(states_where_correct(l, m.action_name(r.action)) == std::set<std::string>{"S" + std::to_string(k + 1)});
  }
  // ... and the text's example: <FLUSH B R> shows in S1-S3 but is correct only in S3.
  CHECK(states_showing(l, "<FLUSH B R>") == std::set<std::string>{"S1", "S2", "S3"});
}

TEST_CASE("Table 5.2's transitions observe what first shows in the state where the next action is due") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  const Model m = controller_model("task1", "dact-is-nocomm");
  const Controller& c = *m.controller;
  REQUIRE(c.istate.size() == 7);
  for (const auto& t : c.istate) {
    // The first state (along the linear task) where an action needs the new internal state.
    int due = 0;
    for (const auto& r : c.act)
      if (r.in == t.to) {
        const auto where = states_where_correct(l, m.action_name(r.action));
        REQUIRE(where.size() == 1);
        const int k = std::stoi(where.begin()->substr(1));
        due = due == 0 ? k : std::min(due, k);
      }
    const std::string x = m.obs_name(t.on);
    INFO(c.istates.name(t.in) << " --" << x << "--> " << c.istates.name(t.to) << ", due in S" << due);
    REQUIRE(due > 0);
    const auto showing = states_showing(l, x);
    CHECK(showing.count("S" + std::to_string(due)) == 1);
    for (int k = 1; k < due; ++k) CHECK(showing.count("S" + std::to_string(k)) == 0);
  }
}

TEST_CASE("Each Table 5.3 rule can fire only in the state where its action is correct") {
  // With every message a robot could receive in a state (true sites only, as with the noise off).
  const Layout l = read_layout_file(example_path("task1.yaml"));
  const Model m = controller_model("task1", "dact-nois-comm");
  const Controller& c = *m.controller;
  for (const auto& r : c.act) {
    std::set<std::string> can_fire;
    for (const auto& s : l.states) {
      if (l.is_terminal(l.find_state(s.name).value())) continue;
      const auto here = shown(s.grid);
      bool ok = here.count(m.obs_name(r.on)) > 0;
      for (MessageId need : r.needs) {
        bool sent = false;
        for (const auto& k : c.comm) sent = sent || (k.send == need && here.count(m.obs_name(k.on)));
        ok = ok && sent;
      }
      if (ok) can_fire.insert(s.name);
    }
    INFO(m.obs_name(r.on) << " -> " << m.action_name(r.action));
    CHECK(can_fire == states_where_correct(l, m.action_name(r.action)));
  }
}

TEST_CASE("A controller file with an error is reported at its own line") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  const std::string text =
      "# comment\n"
      "controller:\n"
      "  act:\n"
      "    - \"Act(<FLUSH B R>, *, {}, <G RIGHT FLUSH R B>) = 1\"\n";  // not the action's trigger
  try {
    model_file(l, {}, "task1.yaml", controller_from_string(text, "bad.yaml"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("bad.yaml:4:") && Catch::Contains("trigger"));
  }
  CHECK_THROWS_WITH(controller_from_string("name: x\ncontroller: {}\n", "c.yaml"), Catch::Contains("c.yaml:1:1:"));
  CHECK_THROWS_AS(controller_from_string("controller: [\n", "c.yaml"), InputError);
}
