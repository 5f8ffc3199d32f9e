// The controller checks (issue 4, section 2) on hand-built models with known answers: troublesome
// aliasing guarded and unguarded, rules that never fire, dead ends with witnesses, the class check.
#include "Examples.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;
using test::action;
using test::obs;
using test::state;
using test::with_code;

namespace {

ControllerReport run(const Model& m, bool chain = true) {
  ControllerCheckOptions o;
  o.use_chain = chain;
  return check_controller(m, o);
}

}  // namespace

TEST_CASE("the stateless controller has unguarded troublesome aliasing of <x> between S0 and S1 for <b>", "[checks][aliasing]") {
  for (int robots : {1, 2, 3}) {
    INFO(robots << " robots");
    Model m = test::example_model("aliasing/stateless.yaml", robots);
    ControllerReport r = run(m);
    auto t = with_code(r.findings, "troublesome-aliasing");
    REQUIRE(t.size() == 1);
    CHECK(t[0]->severity == Severity::Warning);
    CHECK(t[0]->states == std::vector<StateId>{state(m, "S0")});
    CHECK(t[0]->related_states == std::vector<StateId>{state(m, "S1")});
    CHECK(t[0]->observations == std::vector<ObsId>{obs(m, "<x>")});
    CHECK(t[0]->actions == std::vector<ActionId>{action(m, "<b>")});
    CHECK(t[0]->rules == std::vector<std::string>{"Act(<x>, *, {}, <b>) = 1"});
    CHECK(t[0]->istates.empty());
    CHECK(t[0]->messages.empty());
    CHECK(t[0]->message.find("Nothing guards it") != std::string::npos);
    CHECK(with_code(r.findings, "guarded-aliasing").empty());
    CHECK_FALSE(has_error(r.findings));
    CHECK(r.aliasing.harmless == 0);
  }
}

TEST_CASE("the same aliasing pair guarded by internal state m1 gives no warning", "[checks][aliasing]") {
  Model m = test::example_model("aliasing/internal-state.yaml");
  ControllerReport r = run(m);
  CHECK(with_code(r.findings, "troublesome-aliasing").empty());
  auto g = with_code(r.findings, "guarded-aliasing");
  REQUIRE(g.size() == 1);
  CHECK(g[0]->severity == Severity::Note);
  CHECK(g[0]->states == std::vector<StateId>{state(m, "S0")});
  CHECK(g[0]->istates == std::vector<IStateId>{*m.controller->istates.find("m1")});
  CHECK(count_severity(r.findings, Severity::Warning) == 0);
  REQUIRE(r.aliasing.cases.size() == 1);
  CHECK(r.aliasing.cases[0].istate_holds);
}

TEST_CASE("the same aliasing pair guarded by message c0 gives no warning with two robots", "[checks][aliasing]") {
  Model m = test::example_model("aliasing/communication.yaml", 2);
  ControllerReport r = run(m);
  CHECK(with_code(r.findings, "troublesome-aliasing").empty());
  auto g = with_code(r.findings, "guarded-aliasing");
  REQUIRE(g.size() == 1);
  CHECK(g[0]->messages == std::vector<MessageId>{*m.controller->messages.find("c0")});
  CHECK(g[0]->message.find("message c0 (never sent there)") != std::string::npos);
  CHECK(count_severity(r.findings, Severity::Warning) == 0);
  CHECK_FALSE(has_error(r.findings));
}

TEST_CASE("with one robot the communication controller is stuck: an error with a witness from the start", "[checks][dead-end]") {
  Model m = test::example_model("aliasing/communication.yaml", 1);
  ControllerReport r = run(m);
  CHECK(has_error(r.findings));
  auto stuck = with_code(r.findings, "stuck-class");
  REQUIRE(stuck.size() == 1);
  CHECK(stuck[0]->severity == Severity::Error);
  CHECK(stuck[0]->states == std::vector<StateId>{state(m, "S1")});
  REQUIRE(stuck[0]->witness.size() == 2);
  CHECK(stuck[0]->witness[0].state == "(S0, m0:1)");
  CHECK(stuck[0]->witness[1].state == "(S1, m0:1)");
  CHECK(stuck[0]->witness[1].probability == Approx(0.5));
  // Statically: <b> needs c0, which only another robot seeing <z> could send.
  auto never = with_code(r.findings, "unreachable-rule");
  REQUIRE(never.size() == 1);
  CHECK(never[0]->rules == std::vector<std::string>{"Act(<x>, *, {c0}, <b>) = 1"});
  CHECK(never[0]->message.find("not enough senders") != std::string::npos);
  auto dead = with_code(r.findings, "dead-end");
  REQUIRE(dead.size() == 1);
  CHECK(dead[0]->severity == Severity::Error);
  CHECK(r.chain.exact);  // the stuck class was confirmed on the chain in rationals
}

TEST_CASE("a success probability that underflows to 0 in doubles is a warning that says so, not an error", "[checks][chain]") {
  // N / (2^N - 1) with a million robots is far below the smallest double.
  Model m = test::example_model("aliasing/internal-state.yaml", 1000000);
  ControllerReport r = run(m);
  REQUIRE(r.chain.built);
  CHECK_FALSE(r.chain.exact);
  CHECK_FALSE(has_error(r.findings));
  auto f = with_code(r.findings, "never-succeeds");
  REQUIRE(f.size() == 1);
  CHECK(f[0]->severity == Severity::Warning);
  CHECK(f[0]->message.find("underflowed") != std::string::npos);
}

TEST_CASE("a controller missing the rule for one edge is stuck: dead end, untakeable edge and a witness", "[checks][dead-end]") {
  Model m = test::example_model("checks/missing-rule.yaml");
  ControllerReport r = run(m);
  auto dead = with_code(r.findings, "dead-end");
  REQUIRE(dead.size() == 1);
  CHECK(dead[0]->severity == Severity::Error);
  CHECK(dead[0]->states == std::vector<StateId>{state(m, "S1")});
  auto edge = with_code(r.findings, "untakeable-edge");
  REQUIRE(edge.size() == 1);
  CHECK(edge[0]->states == std::vector<StateId>{state(m, "S1"), state(m, "S2")});
  auto stuck = with_code(r.findings, "stuck-class");
  REQUIRE(stuck.size() == 1);
  CHECK(stuck[0]->severity == Severity::Error);
  REQUIRE(stuck[0]->witness.size() == 2);
  CHECK(stuck[0]->witness.front().state == "(S0, m0:2)");
  CHECK(stuck[0]->witness.back().state == "(S1, m0:2)");
  CHECK(stuck[0]->witness.back().probability == Approx(1.0));
  CHECK(r.chain.built);
  CHECK_FALSE(r.chain.success_reachable);

  SECTION("without the chain the static dead end is still an error") {
    ControllerReport s = run(m, false);
    CHECK(has_error(s.findings));
    CHECK(with_code(s.findings, "stuck-class").empty());
    CHECK(with_code(s.findings, "chain-skipped").empty());  // not requested: nothing to report
  }
}

TEST_CASE("an internal-state guard that a robot can hold in the wrong state is a warning", "[checks][aliasing]") {
  Model m = test::example_model("checks/leaky-guard.yaml");
  ControllerReport r = run(m);
  auto t = with_code(r.findings, "troublesome-aliasing");
  REQUIRE(t.size() == 1);
  CHECK(t[0]->istates == std::vector<IStateId>{*m.controller->istates.find("m1")});
  CHECK(t[0]->message.find("can be in it (on the exact chain)") != std::string::npos);

  SECTION("when <a> always leaves S0, the exact chain shows the guard holds; the static analysis cannot") {
    const StateId s0 = state(m, "S0");
    for (auto& e : m.world.P.by_state[static_cast<std::size_t>(s0)])
      if (e.action == action(m, "<a>")) {
        e.outcomes.resize(1);
        e.outcomes[0].p = Probability::one();
      }
    ControllerReport exact = run(m);
    CHECK(with_code(exact.findings, "troublesome-aliasing").empty());
    REQUIRE(with_code(exact.findings, "guarded-aliasing").size() == 1);
    CHECK(with_code(exact.findings, "guarded-aliasing")[0]->message.find("on the exact chain") != std::string::npos);
    ControllerReport stat = run(m, false);
    REQUIRE(with_code(stat.findings, "troublesome-aliasing").size() == 1);
    CHECK(with_code(stat.findings, "troublesome-aliasing")[0]->message.find("the exact chain was not built") != std::string::npos);
  }
}

TEST_CASE("each rule that can never fire is named with its reason", "[checks][rules]") {
  Model m = test::example_model("checks/never-fires.yaml");
  ControllerReach reach = controller_reach(m);
  const Controller& c = *m.controller;
  REQUIRE(c.istate.size() == 1);
  CHECK(reach.istate.never[0] == NeverFires::IStateNeverHeld);
  CHECK(reach.comm.never == std::vector<NeverFires>{NeverFires::No, NeverFires::No, NeverFires::Shadowed});
  CHECK(reach.comm.shadowed_by[2] == 1);
  CHECK(reach.act.never == std::vector<NeverFires>{NeverFires::No, NeverFires::Shadowed, NeverFires::ZeroProbability,
                                                   NeverFires::IStateNeverHeld, NeverFires::MessageNeverSent,
                                                   NeverFires::MessageNeverSent, NeverFires::No});
  CHECK(reach.act.shadowed_by[1] == 0);

  ControllerReport r = run(m);
  auto never = with_code(r.findings, "unreachable-rule");
  CHECK(never.size() == 7);
  CHECK(count_severity(r.findings, Severity::Error) == 0);
  int notes = 0;
  for (const Finding* f : never) notes += f->severity == Severity::Note ? 1 : 0;
  CHECK(notes == 1);  // only p = 0, an explicit choice
}

TEST_CASE("the class is read off the rules and a different declared class is a warning with the reason", "[checks][class]") {
  Model m = test::example_model("aliasing/stateless.yaml");
  m.controller->declared = ControllerClass::parse("DAct-IS-Comm");
  ControllerReport r = run(m);
  CHECK(r.derived.str() == "DAct-NoIS-NoComm");
  auto f = with_code(r.findings, "class-mismatch");
  REQUIRE(f.size() == 1);
  CHECK(f[0]->severity == Severity::Warning);
  CHECK(f[0]->message.find("NoIS because") != std::string::npos);
  CHECK(f[0]->message.find("NoComm because") != std::string::npos);

  Model leaky = test::example_model("checks/leaky-guard.yaml");
  ControllerReport same = run(leaky);
  CHECK(with_code(same.findings, "class-mismatch").empty());
  CHECK(same.reasons.internal_state == "IState(m0, <y>, m1) = 1 has p > 0");
}

TEST_CASE("a chain beyond --max-states becomes a note, never an exception", "[checks][chain]") {
  Model m = test::example_model("aliasing/internal-state.yaml", 3);
  ControllerCheckOptions o;
  o.max_states = 1;
  ControllerReport r;
  REQUIRE_NOTHROW(r = check_controller(m, o));
  CHECK_FALSE(r.chain.built);
  auto f = with_code(r.findings, "chain-skipped");
  REQUIRE(f.size() == 1);
  CHECK(f[0]->severity == Severity::Note);
  // The static guard still holds: m1 is only reached in S1.
  CHECK(with_code(r.findings, "troublesome-aliasing").empty());
}

namespace {

// S0 --<a>--> S1 on <x>; S1 has no rule, so the chain has a closed class and the checks want to
// confirm it in rationals. `outcomes` is P(S0, <a>, .).
Model stuck_after_one_step(const std::string& outcomes) {
  return read_model_string("format: mrsc/1\nrobots: 2\nworld:\n  states:\n    S0:\n      observe: {\"<x>\": 1}\n"
                           "      act:\n        \"<a>\": " + outcomes + "\n    S1:\n      observe: {\"<z>\": 1}\n"
                           "      act:\n        \"<b>\": {S2: 1}\ntask:\n  start: S0\n  terminal: [S2]\n"
                           "  edges: [[S0, S1], [S1, S2]]\ncontroller:\n  act:\n    - \"Act(<x>, *, {}, <a>) = 1\"\n",
                           "stuck.yaml")
      .model;
}

}  // namespace

TEST_CASE("sums within the 1e-9 tolerance and 1e-400 are checked without an internal error (issue 12, defect 3)", "[checks][chain][exact]") {
  for (const char* outcomes : {"{S1: 0.5, stay: 0.4999999999}", "{S1: 1e-400, stay: 1}"}) {
    INFO(outcomes);
    const Model m = stuck_after_one_step(outcomes);
    ControllerReport r;
    REQUIRE_NOTHROW(r = run(m));  // was AnalysisError "internal check failed ... please report this"
    CHECK_FALSE(r.chain.exact);
    auto note = with_code(r.findings, "not-confirmed-exactly");
    REQUIRE(note.size() == 1);
    CHECK(note[0]->severity == Severity::Note);
    CHECK_THAT(note[0]->message, Catch::Contains("the outcomes of <a> in state 'S0' sum to") && Catch::Contains("not exactly 1"));
    CHECK(note[0]->loc.line == 8);
    CHECK_FALSE(with_code(r.findings, "stuck-class").empty());
  }
  // Exact sums are still confirmed exactly.
  ControllerReport exact = run(stuck_after_one_step("{S1: 0.5, stay: 0.5}"));
  CHECK(exact.chain.exact);
  CHECK(with_code(exact.findings, "not-confirmed-exactly").empty());
}

TEST_CASE("a stop asked during the chain build ends check_controller, it is not turned into a skipped chain", "[checks][chain][stop]") {
  StopCondition::reset_signals();
  StopCondition stop;
  stop.set_time_limit(1e-9);
  ControllerCheckOptions o;
  o.stop = &stop;
  CHECK_THROWS_AS(check_controller(test::example_model("aliasing/internal-state.yaml", 3), o), StoppedError);
}
