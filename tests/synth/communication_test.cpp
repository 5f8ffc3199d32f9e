// Method 3 (Fig. 4.6): the aliasing example guarded by the message of the unique observation, the
// colouring of `mrsc color`, and Construction Task 1 against Table 5.3.
#include <catch2/catch.hpp>

#include "mrsc/parse/ModelWriter.hpp"
#include "synth/Fixtures.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"

using namespace mrsc;
using namespace mrsc::synth;

namespace {

SynthOptions comm(double noise_floor = 0.0) {
  SynthOptions o;
  o.method = Method::DActNoISComm;
  o.noise_floor = noise_floor;
  return o;
}

std::vector<std::string> texts(const Model& m) {
  std::vector<std::string> out;
  for (const auto& r : m.controller->comm) out.push_back(rule_text(m, r));
  for (const auto& r : m.controller->act) out.push_back(rule_text(m, r));
  return out;
}

double p_success(const Model& m) { return analyze(m, {}).p_success.value; }

}  // namespace

TEST_CASE("method 3 guards the aliased action with the message of the observation unique to S1", "[synth][comm][aliasing]") {
  const Model m = test::aliasing_world(2);
  const std::vector<std::string> expected{"Comm(<z>, c0) = 1", "Act(<y>, *, {}, <a>) = 1", "Act(<x>, *, {c0}, <b>) = 1"};
  for (MessageSet set : {MessageSet::Relative, MessageSet::Unique}) {
    SynthOptions o = comm();
    o.communication.message_set = set;
    const SynthesisResult r = synthesize(m, o);
    CHECK(texts(r.model) == expected);
    CHECK(p_success(r.model) == Approx(2.0 / 3).margin(1e-12));
    CHECK_FALSE(has_error(check_controller(r.model).findings));
  }
  // One robot cannot hear a message while it acts (docs/construction.md): the class cannot succeed.
  Model one = synthesize(m, comm()).model;
  one.robots = 1;
  CHECK(p_success(one) == 0.0);
}

TEST_CASE("method 3 assigns messages with the colouring of mrsc color", "[synth][comm][coloring]") {
  // examples/checks/interference.yaml: greedy smallest-last uses 4 messages, the exact colouring 3.
  const Model m = test::example("examples/checks/interference.yaml");
  for (const auto& [kind, colours] : std::vector<std::pair<ColoringKind, int>>{{ColoringKind::Greedy, 4}, {ColoringKind::Exact, 3}}) {
    SynthOptions o = comm();
    o.communication.coloring = kind;
    const SynthesisResult r = synthesize(m, o);
    CHECK(r.model.controller->messages.size() == colours);
    CHECK(r.model.controller->comm.size() == 6);
    CHECK_FALSE(has_error(check_controller(r.model).findings));
  }
}

TEST_CASE("method 3 on Construction Task 1 guards the states of Table 5.3", "[synth][comm][construction]") {
  const Model world = test::example("examples/construction/task1-world.yaml");
  const Model table = test::example("examples/construction/task1-dact-nois-comm.yaml");
  const SynthesisResult r = synthesize(world, comm(0.06));
  const Controller& got = *r.model.controller;
  const Controller& want = *table.controller;
  REQUIRE(got.act.size() == want.act.size());
  for (std::size_t i = 0; i < got.act.size(); ++i) {
    CHECK(got.act[i].on == table.controller->act[i].on);
    CHECK(got.act[i].action == table.controller->act[i].action);
    CHECK(got.act[i].needs.size() == want.act[i].needs.size());  // the same rules need one message
  }
  CHECK(got.comm.size() == want.comm.size());
  CHECK(got.messages.size() <= want.messages.size());
  // As in the table, <FLUSH B G> (for S5) and <FLUSH B Y> (for S9) share a message.
  const auto message_of = [&](const std::string& obs) {
    for (const auto& c : got.comm)
      if (r.model.obs_name(c.on) == obs) return got.messages.name(c.send);
    return std::string("none");
  };
  CHECK(message_of("<FLUSH B G>") == message_of("<FLUSH B Y>"));
  CHECK(message_of("<FLUSH B G>") != "none");
  CHECK(p_success(r.model) > 1000 * p_success(synthesize(world, SynthOptions{}).model));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
}

TEST_CASE("method 3 reports the states it cannot guard as fundamentally unobservable", "[synth][comm][construction]") {
  const Model world = test::example("examples/construction/task1-world.yaml");
  const SynthesisResult r = synthesize(world, comm());
  std::vector<std::string> unguarded;
  for (const auto& d : r.decisions)
    if (d.kind == "unobservable") unguarded.push_back(d.text.substr(0, d.text.find(' ')));
  CHECK(unguarded == std::vector<std::string>{"S3", "S8", "S9"});
}
