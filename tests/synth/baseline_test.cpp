// Method 1 (Fig. 4.4): the rules are exactly those the figure enumerates (checked by an independent
// enumeration on random models), the alpha variant, and Table 5.1 on Construction Task 1.
#include <catch2/catch.hpp>

#include "mrsc/parse/ModelWriter.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "synth/Fixtures.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"

#include <set>

using namespace mrsc;
using namespace mrsc::synth;

namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

// Fig. 4.4, lines 11-13, written out again: every edge (u, v) in order, every x with O(u, x) > 0 in u's
// order, every action u lists (in its order) with P(u, a, v) > 0 that a robot seeing x may do.
std::vector<std::pair<ObsId, ActionId>> figure_4_4(const Model& m) {
  std::vector<std::pair<ObsId, ActionId>> out;
  std::set<std::pair<ObsId, ActionId>> seen;
  for (const TaskEdge& e : m.task.edges) {
    if (m.task.is_terminal(e.from)) continue;
    for (const ObservationWeight& w : m.world.O.of(e.from)) {
      if (!(w.p.value() > 0)) continue;
      for (const ActionEffect& eff : m.world.P.by_state[z(e.from)]) {
        double to_v = 0;
        for (const Outcome& o : eff.outcomes)
          if (o.kind == Outcome::Kind::Task && o.target == e.to) to_v += o.p.value();
        if (!(to_v > 0)) continue;
        const auto& trig = m.world.action_specs[z(eff.action)].trigger;
        if (trig && *trig != w.obs) continue;
        if (seen.insert({w.obs, eff.action}).second) out.push_back({w.obs, eff.action});
      }
    }
  }
  return out;
}

SynthOptions method1() {
  SynthOptions o;
  o.method = Method::DActNoISNoComm;
  return o;
}

}  // namespace

TEST_CASE("method 1 gives exactly the rules of Fig. 4.4, in its order, on random models", "[synth][baseline]") {
  int with_triggers = 0, rules = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    Model m = test::random_model(seed);
    m.controller.reset();
    // Give some actions a trigger (the random models have none), so that the trigger condition is exercised.
    std::uint64_t bits = seed * 0x9E3779B97F4A7C15ULL;
    for (ActionId a = 0; a < m.world.actions.size(); ++a, bits >>= 3)
      if ((bits & 3) == 0 && m.world.observations.size() > 0) {
        m.world.action_specs[z(a)].trigger = static_cast<ObsId>((bits >> 2) % static_cast<std::uint64_t>(m.world.observations.size()));
        ++with_triggers;
      }
    const SynthesisResult r = synthesize(m, method1());
    const auto expected = figure_4_4(m);
    const auto& act = r.model.controller->act;
    REQUIRE(act.size() == expected.size());
    for (std::size_t i = 0; i < act.size(); ++i) {
      CHECK(act[i].on == expected[i].first);
      CHECK(act[i].action == expected[i].second);
      CHECK(act[i].in == kAnyIState);
      CHECK(act[i].needs.empty());
      CHECK(act[i].p.is_one());
    }
    CHECK(r.model.controller->istate.empty());
    CHECK(r.model.controller->comm.empty());
    rules += static_cast<int>(act.size());
  }
  CHECK(with_triggers > 50);
  CHECK(rules > 150);
}

TEST_CASE("method 1 on Construction Task 1 is Table 5.1 rule for rule", "[synth][baseline][construction]") {
  const Model world = test::example("examples/construction/task1-world.yaml");
  const Model table = test::example("examples/construction/task1-dact-nois-nocomm.yaml");
  const SynthesisResult r = synthesize(world, method1());
  const auto& got = r.model.controller->act;
  const auto& want = table.controller->act;
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(rule_text(r.model, got[i]) == rule_text(table, want[i]));
  CHECK(classify(*r.model.controller).str() == "DAct-NoIS-NoComm");
}

TEST_CASE("the probability of being correct weighs each state's observation by the forward step of the action", "[synth][baseline][alpha]") {
  const Model m = test::aliasing_world(2);
  const ObsId x = *m.world.observations.find("<x>"), y = *m.world.observations.find("<y>");
  const ActionId a = *m.world.actions.find("<a>"), b = *m.world.actions.find("<b>");
  // <y> occurs only in S0, where <a> moves the task on: 1. <x> occurs in S0 and S1 (1/2 each); <b> is
  // correct in S1 only: (1/2 * 1) / (1/2 + 1/2) = 1/2.
  CHECK(probability_correct(m, y, a) == 1);
  CHECK(probability_correct(m, x, b) == mpq_class(1, 2));

  SynthOptions o = method1();
  o.baseline.alpha = 0.6;
  const SynthesisResult r = synthesize(m, o);
  REQUIRE(r.model.controller->act.size() == 1);
  CHECK(rule_text(r.model, r.model.controller->act[0]) == "Act(<y>, *, {}, <a>) = 1");
  bool dropped = false;
  for (const auto& d : r.decisions) dropped = dropped || (d.kind == "alpha" && d.rules.at(0) == "Act(<x>, *, {}, <b>) = 1");
  CHECK(dropped);
  o.baseline.alpha = 0.5;  // "above alpha": 1/2 is not kept
  CHECK(synthesize(m, o).model.controller->act.size() == 1);
  o.baseline.alpha = 0.49;
  CHECK(synthesize(m, o).model.controller->act.size() == 2);
}

TEST_CASE("method 1 on the aliasing example is the stateless controller of the worked example", "[synth][baseline][aliasing]") {
  const Model m = test::aliasing_world(2);
  const SynthesisResult r = synthesize(m, method1());
  REQUIRE(r.model.controller->act.size() == 2);
  CHECK(rule_text(r.model, r.model.controller->act[0]) == "Act(<y>, *, {}, <a>) = 1");
  CHECK(rule_text(r.model, r.model.controller->act[1]) == "Act(<x>, *, {}, <b>) = 1");
  CHECK(analyze(r.model, {}).p_success.value == Approx(0.25).margin(1e-12));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
  CHECK(r.evaluations == 0);
}
