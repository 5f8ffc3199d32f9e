// One rule of docs/semantics.md per test, each on a model built so that getting that rule wrong
// changes the answer: fall-through, IState on the pre-update m, Act on the updated m, one message, ⊥.
#include "support/AliasingModels.hpp"

#include "mrsc/montecarlo/Simulate.hpp"
#include "support/ModelBuilder.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;
using namespace mrsc::mc;
using mrsc::test::ModelBuilder;
using mrsc::test::q;

namespace {

SimulationResult run(const Model& m, std::uint64_t trials = 100000) {
  SimulationOptions o;
  o.trials = trials;
  o.threads = 2;
  o.confidence = 0.999;
  o.max_rounds = 10000;
  return simulate(m, o);
}

bool inside(const ProportionInterval& ci, double p) { return ci.low <= p && p <= ci.high; }

// One task state S0 that always shows <x>; <good> leads to the terminal T, <bad> fails.
ModelBuilder one_step(int robots = 1) {
  ModelBuilder b;
  b.robots(robots).state("S0").terminal("T").edge("S0", "T").observe("S0", "<x>", q("1"))
      .outcome("S0", "<good>", "T", q("1")).outcome("S0", "<bad>", "fail", q("1"));
  return b;
}

}  // namespace

TEST_CASE("Act rules fall through in file order: the second fires with (1 - p1) p2", "[rules]") {
  // Per round: <good> 1/3, <bad> (2/3)(1/2) = 1/3, nothing 1/3; so P(success) = 1/2. Were the
  // second rule not tried after the first failed to fire, it would be 1.
  const Model m = one_step().act_rule("<x>", "*", {}, "<good>", q("1/3")).act_rule("<x>", "*", {}, "<bad>", q("1/2")).build();
  const SimulationResult r = run(m);
  CHECK(inside(r.p_success, 0.5));
  CHECK(r.rounds.low <= 1.5);  // the round ends with probability 2/3: mean 3/2
  CHECK(1.5 <= r.rounds.high);
}

TEST_CASE("IState rules fall through, at most one fires, and they match the internal state before the update", "[rules]") {
  // IState(m0, <x>, m1) = 1/2, then IState(*, <x>, m2) = 1, then IState(m1, <x>, m3) = 1: after the
  // first round m is m1 or m2 with 1/2 each; never m3 (that would need a second rule firing on the
  // updated m1). Act on m3 fails, on m1 and m2 acts <good> / <bad>.
  const Model m = one_step()
                      .istate("m1").istate("m2").istate("m3")
                      .istate_rule("m0", "<x>", "m1", q("1/2"))
                      .istate_rule("*", "<x>", "m2", q("1"))
                      .istate_rule("m1", "<x>", "m3", q("1"))
                      .act_rule("<x>", "m3", {}, "<bad>", q("1"))
                      .act_rule("<x>", "m1", {}, "<good>", q("1"))
                      .act_rule("<x>", "m2", {}, "<bad>", q("1"))
                      .build();
  const SimulationResult r = run(m);
  CHECK(inside(r.p_success, 0.5));
  CHECK(r.rounds.mean == 1.0);
}

TEST_CASE("Act rules see the internal state after this round's update", "[rules]") {
  // IState(m0, <x>, m1) then Act(<x>, m1, {}, <good>): the act happens in round 1 itself.
  const Model m = one_step().istate_rule("m0", "<x>", "m1", q("1")).act_rule("<x>", "m1", {}, "<good>", q("1")).build();
  const SimulationResult r = run(m, 1000);
  CHECK(r.successes == 1000);
  CHECK(r.rounds.mean == 1.0);
}

TEST_CASE("a robot sends at most one message: that of the first Comm rule that fires", "[rules]") {
  // Comm(<x>, c0) = 1/4 then Comm(<x>, c1) = 1: one robot sends c0 (1/4) or c1 (3/4), never both.
  // Act(<x>, *, {c0, c1}, <bad>) can then never fire; {c0} gives <good>, {c1} gives <bad>.
  const Model m = one_step()
                      .comm_rule("<x>", "c0", q("1/4"))
                      .comm_rule("<x>", "c1", q("1"))
                      .act_rule("<x>", "*", {"c0", "c1"}, "<bad>", q("1"))
                      .act_rule("<x>", "*", {"c0"}, "<good>", q("1"))
                      .act_rule("<x>", "*", {"c1"}, "<bad>", q("1"))
                      .build();
  const SimulationResult r = run(m);
  CHECK(inside(r.p_success, 0.25));
}

TEST_CASE("every robot receives every message of the round; an Act rule needs all it lists and ignores others", "[rules]") {
  // Two robots: each sends c0 or c1 (1/2 each); Act needs {c0, c1}: fires for both robots exactly
  // when they sent different messages (1/2), and then the first <good> ends the trial.
  const Model m = one_step(2)
                      .comm_rule("<x>", "c0", q("1/2"))
                      .comm_rule("<x>", "c1", q("1"))
                      .act_rule("<x>", "*", {"c0", "c1"}, "<good>", q("1"))
                      .build();
  const SimulationResult r = run(m);
  CHECK(r.successes == r.trials);
  CHECK(r.rounds.low <= 2.0);  // geometric with success 1/2 per round
  CHECK(2.0 <= r.rounds.high);
}

TEST_CASE("observing nothing matches no rule", "[rules]") {
  // O(S0, <x>) = 1/4, so ⊥ with 3/4; Act(<x>) = 1 succeeds: the mean number of rounds is 4.
  ModelBuilder b;
  b.state("S0").terminal("T").edge("S0", "T").observe("S0", "<x>", q("1/4")).outcome("S0", "<good>", "T", q("1"));
  const SimulationResult r = run(b.act_rule("<x>", "*", {}, "<good>", q("1")).build());
  CHECK(r.successes == r.trials);
  CHECK(r.rounds.low <= 4.0);
  CHECK(4.0 <= r.rounds.high);
}

TEST_CASE("observations and outcomes are drawn with the model's probabilities", "[rules]") {
  // <x1> 1/2, <x2> 1/3, <x3> 1/6 lead to T1, to a split {T1: 1/5, T2: 3/5, fail: 1/5}, and to T3.
  ModelBuilder b;
  b.state("S0").terminal("T1").terminal("T2").terminal("T3").edge("S0", "T1").edge("S0", "T2").edge("S0", "T3")
      .observe("S0", "<x1>", q("1/2")).observe("S0", "<x2>", q("1/3")).observe("S0", "<x3>", q("1/6"))
      .outcome("S0", "<a1>", "T1", q("1"))
      .outcome("S0", "<a2>", "T1", q("1/5")).outcome("S0", "<a2>", "T2", q("3/5")).outcome("S0", "<a2>", "fail", q("1/5"))
      .outcome("S0", "<a3>", "T3", q("1"))
      .act_rule("<x1>", "*", {}, "<a1>", q("1")).act_rule("<x2>", "*", {}, "<a2>", q("1"))
      .act_rule("<x3>", "*", {}, "<a3>", q("1"));
  const Model m = b.build();
  const SimulationResult r = run(m);
  auto ended = [&](const char* t) { return wilson(r.ended_in[static_cast<std::size_t>(test::state(m, t))], r.trials, 0.999); };
  CHECK(inside(ended("T1"), 1.0 / 2 + 1.0 / 15));
  CHECK(inside(ended("T2"), 1.0 / 5));
  CHECK(inside(ended("T3"), 1.0 / 6));
  CHECK(inside(r.p_failure, 1.0 / 15));
}

TEST_CASE("the order of the acting robots is drawn afresh, uniformly, in every round", "[rules]") {
  // In round 1 each robot becomes A or B for good (1/2 each). A does <a>: S0 -> S1 in S0, fails in
  // S1. B does <b>: nothing in S0, S1 -> T in S1. One A and one B (1/2): <a> first then <b> succeeds
  // in round 1 (1/2); <b> first leaves S1 for round 2, where <b> first succeeds (1/2): 3/4. Two A
  // fail, two B never end. So P(success within 5 rounds) = 3/8. (Applying the robots in a fixed
  // order would always succeed with one A and one B, giving 1/2.)
  ModelBuilder b;
  b.robots(2).state("S0").state("S1").terminal("T").edge("S0", "S1").edge("S1", "T")
      .observe("S0", "<x>", q("1")).observe("S1", "<x>", q("1"))
      .outcome("S0", "<a>", "S1", q("1")).outcome("S0", "<b>", "stay", q("1"))
      .outcome("S1", "<a>", "fail", q("1")).outcome("S1", "<b>", "T", q("1"))
      .istate("mA").istate("mB")
      .istate_rule("m0", "<x>", "mA", q("1/2")).istate_rule("m0", "<x>", "mB", q("1"))
      .act_rule("<x>", "mA", {}, "<a>", q("1")).act_rule("<x>", "mB", {}, "<b>", q("1"));
  SimulationOptions o;
  o.trials = 100000;
  o.threads = 2;
  o.confidence = 0.999;
  o.max_rounds = 5;
  const SimulationResult r = simulate(b.build(), o);
  CHECK(inside(r.p_success, 3.0 / 8));
  CHECK(inside(r.p_failure, 1.0 / 4 + 1.0 / 8));
  CHECK(inside(r.p_timeout, 1.0 / 4));
}
