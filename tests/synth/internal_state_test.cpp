// Method 2 (Fig. 4.5): internal state resolves the aliasing example as a person would, and on
// Construction Task 1 it gives the structure of Table 5.2 (docs/synthesis.md explains the differences).
#include <catch2/catch.hpp>

#include "mrsc/parse/ModelWriter.hpp"
#include "support/LargeModels.hpp"
#include "synth/Fixtures.hpp"
#include "mrsc/synth/Structure.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"

using namespace mrsc;
using namespace mrsc::synth;

namespace {

SynthOptions method(Method m, double noise_floor = 0.0) {
  SynthOptions o;
  o.method = m;
  o.noise_floor = noise_floor;
  return o;
}

std::vector<std::string> texts(const Model& m) {
  std::vector<std::string> out;
  for (const auto& r : m.controller->istate) out.push_back(rule_text(m, r));
  for (const auto& r : m.controller->comm) out.push_back(rule_text(m, r));
  for (const auto& r : m.controller->act) out.push_back(rule_text(m, r));
  return out;
}

double p_success(const Model& m) { return analyze(m, {}).p_success.value; }

}  // namespace

TEST_CASE("method 2 resolves the aliasing example with a transition on the observation only S1 gives", "[synth][is][aliasing]") {
  const Model m = test::aliasing_world(2);
  const SynthesisResult r = synthesize(m, method(Method::DActISNoComm));
  CHECK(texts(r.model) == std::vector<std::string>{"IState(m0, <z>, m1) = 1", "Act(<y>, m0, {}, <a>) = 1", "Act(<x>, m1, {}, <b>) = 1"});
  // The numbers of examples/aliasing/internal-state.yaml: 1, 2/3 and 3/7 for 1, 2 and 3 robots.
  for (const auto& [robots, expected] : std::vector<std::pair<int, double>>{{1, 1.0}, {2, 2.0 / 3}, {3, 3.0 / 7}}) {
    Model n = r.model;
    n.robots = robots;
    CHECK(p_success(n) == Approx(expected).margin(1e-12));
  }
  CHECK(p_success(r.model) > p_success(synthesize(m, method(Method::DActNoISNoComm)).model));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
  int aliasing = 0;
  for (const auto& d : r.decisions)
    if (d.kind == "aliasing") {
      ++aliasing;
      REQUIRE(d.candidates.size() == 1);
      CHECK(d.candidates[0].label == "<z> (first in S1)");
      CHECK(d.candidates[0].chosen);
      CHECK(d.rules == std::vector<std::string>{"IState(m0, <z>, m1) = 1"});
    }
  CHECK(aliasing == 1);
  CHECK(r.evaluations >= 2);
}

TEST_CASE("method 2 on Construction Task 1 has the structure of Table 5.2", "[synth][is][construction]") {
  Model world = test::example("examples/construction/task1-world.yaml");
  world.robots = 3;
  Model table = test::example("examples/construction/task1-dact-is-nocomm.yaml");
  table.robots = 3;
  // Observations at or below 0.06 are misreadings (a true site gives at least 0.098): ignoring them
  // when looking for aliasing is what the dissertation's table does (docs/synthesis.md).
  const SynthesisResult r = synthesize(world, method(Method::DActISNoComm, 0.06));
  const Controller& got = *r.model.controller;
  const Controller& want = *table.controller;
  // The Act rules are Table 5.2's, internal state values included.
  REQUIRE(got.act.size() == want.act.size());
  for (std::size_t i = 0; i < got.act.size(); ++i) CHECK(rule_text(r.model, got.act[i]) == rule_text(table, want.act[i]));
  // The internal states form the same chain m0 -> m1 -> ... -> m7, entered in the same task states;
  // five of the seven observations are the table's.
  REQUIRE(got.istate.size() == want.istate.size());
  int same = 0;
  for (std::size_t i = 0; i < got.istate.size(); ++i) {
    CHECK(got.istates.name(got.istate[i].in) == want.istates.name(want.istate[i].in));
    CHECK(got.istates.name(got.istate[i].to) == want.istates.name(want.istate[i].to));
    same += r.model.obs_name(got.istate[i].on) == table.obs_name(want.istate[i].on) ? 1 : 0;
  }
  CHECK(same == 5);
  CHECK(p_success(r.model) >= p_success(table));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
}

TEST_CASE("method 2 with the literal noise floor still beats the baseline on Construction Task 1", "[synth][is][construction]") {
  Model world = test::example("examples/construction/task1-world.yaml");
  world.robots = 3;
  const SynthesisResult r = synthesize(world, method(Method::DActISNoComm));
  CHECK(p_success(r.model) > 100 * p_success(synthesize(world, method(Method::DActNoISNoComm)).model));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
  bool unresolved = false;  // <CORNER R G> in S9: every observation of S9 already shows, misread, before
  for (const auto& d : r.decisions) unresolved = unresolved || d.kind == "unresolved";
  CHECK(unresolved);
}

TEST_CASE("method 2 on Construction Task 2 marks both branches and is deterministic", "[synth][is][construction]") {
  Model world = test::example("examples/construction/task2-world.yaml");
  world.robots = 2;
  const SynthesisResult a = synthesize(world, method(Method::DActISNoComm, 0.06));
  const SynthesisResult b = synthesize(world, method(Method::DActISNoComm, 0.06));
  CHECK(texts(a.model) == texts(b.model));
  CHECK(a.evaluations == b.evaluations);
  // Two transitions out of m0, one per branch after S2 (Fig. 4.5, lines 10-14).
  int from_m0 = 0;
  for (const auto& rule : a.model.controller->istate) from_m0 += a.model.controller->istates.name(rule.in) == "m0" ? 1 : 0;
  CHECK(from_m0 == 2);
  CHECK(p_success(a.model) > p_success(synthesize(world, method(Method::DActNoISNoComm)).model));
  // Projection keeps every rule reachable: a transition added early on a path (the branch markers come
  // after the aliasing of the same path) re-creates the later ones under it instead of stranding them.
  const ControllerReport report = check_controller(a.model);
  CHECK_FALSE(has_error(report.findings));
  for (const Finding& f : report.findings) CHECK(f.code != "unreachable-rule");
  for (const Decision& d : a.decisions)
    if (d.kind == "aliasing" || d.kind == "branch") CHECK_FALSE(d.rules.empty());  // none superseded
}

TEST_CASE("the task paths of a 20 000-state line are found on a small stack (issue 12, defect 1)", "[synth][scale]") {
  const Model m = mrsc::test::linear_task(20000, false);
  std::vector<std::vector<StateId>> paths;
  mrsc::test::run_with_small_stack([&] { paths = task_paths(m, 10); });
  REQUIRE(paths.size() == 1);
  CHECK(paths[0].size() == 20001);
  CHECK(paths[0].back() == 20000);
}
