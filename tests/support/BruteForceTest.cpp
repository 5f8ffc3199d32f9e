// The brute-force evaluator against values derived by hand from docs/semantics.md: the aliasing
// models of the issue, the worked example, and tiny models that isolate one rule of a round each.
#include "support/BruteForce.hpp"

#include "mrsc/model/Errors.hpp"
#include "support/AliasingModels.hpp"
#include "support/ModelBuilder.hpp"

#include <catch2/catch.hpp>

namespace mrsc::test {
namespace {

mpq_class Q(const char* text) { return q(text).exact(); }

StateId id(const Model& m, const char* state) { return *m.world.states.find(state); }

void check_totals(const BruteForceResult& r) {
  CHECK(r.success + r.failure + r.stuck == 1);
}

}  // namespace

TEST_CASE("The stateless aliasing controller succeeds with 1/2 for one robot and 1/4 for two", "[brute]") {
  auto one = brute_force(stateless(1));
  CHECK(one.success == Q("1/2"));
  CHECK(one.failure == Q("1/2"));
  CHECK(one.stuck == 0);
  auto two = brute_force(stateless(2));
  CHECK(two.success == Q("1/4"));
  CHECK(two.failure == Q("3/4"));
  CHECK(two.stuck == 0);
}

TEST_CASE("The internal-state aliasing controller succeeds with 1, 2/3 and 3/7 for 1, 2 and 3 robots", "[brute]") {
  CHECK(brute_force(internal_state(1)).success == 1);
  CHECK(brute_force(internal_state(2)).success == Q("2/3"));
  auto three = brute_force(internal_state(3));
  CHECK(three.success == Q("3/7"));
  CHECK(three.failure == Q("4/7"));
  check_totals(three);
}

TEST_CASE("The communication aliasing controller is stuck alone and succeeds with 2/3 and 3/7 in groups", "[brute]") {
  auto one = brute_force(communication(1));
  CHECK(one.stuck == 1);
  CHECK(one.success == 0);
  CHECK(one.failure == 0);  // stuck mass is not failure
  CHECK_FALSE(one.expected_rounds.has_value());
  CHECK(one.reach[static_cast<std::size_t>(id(communication(1), "S1"))] == 1);
  auto two = brute_force(communication(2));
  CHECK(two.success == Q("2/3"));
  CHECK(two.stuck == 0);
  CHECK(brute_force(communication(3)).success == Q("3/7"));
}

// docs/semantics.md, "Worked example". One robot: round 1 goes to S1 (<y>, 1/2) or fails (<x>);
// in S1 each round succeeds with 1/2 (<x>) or changes nothing (<z>). Two robots: round 1 always
// ends, S1 is reached when both see <y> (1/4) or when exactly one does and <a> goes first (1/4).
TEST_CASE("The worked example of docs/semantics.md has the hand-derived reach, horizon and rounds", "[brute]") {
  SECTION("one robot") {
    const Model m = stateless(1);
    BruteForceOptions options;
    options.horizon = 4;
    auto r = brute_force(m, options);
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S0"))] == 1);
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S1"))] == Q("1/2"));
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S2"))] == Q("1/2"));
    CHECK(r.terminal[static_cast<std::size_t>(id(m, "S2"))] == Q("1/2"));
    // Success in round k >= 2 has probability 1/2 · (1/2)^(k-1).
    CHECK(r.success_within == std::vector<mpq_class>{0, 0, Q("1/4"), Q("3/8"), Q("7/16")});
    CHECK(r.failure_within == std::vector<mpq_class>{0, Q("1/2"), Q("1/2"), Q("1/2"), Q("1/2")});
    CHECK(*r.expected_rounds == 2);                // 1 + 1/2 · 2
    CHECK(*r.expected_rounds_given_success == 3);  // 1 + a geometric number of rounds of mean 2
    CHECK(r.system_states == 2);
  }
  SECTION("two robots") {
    const Model m = stateless(2);
    BruteForceOptions options;
    options.horizon = 2;
    auto r = brute_force(m, options);
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S0"))] == 1);
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S1"))] == Q("1/2"));
    CHECK(r.reach[static_cast<std::size_t>(id(m, "S2"))] == Q("1/4"));
    CHECK(r.success_within == std::vector<mpq_class>{0, Q("1/4"), Q("1/4")});
    CHECK(*r.expected_rounds == 1);
    CHECK(*r.expected_rounds_given_success == 1);
  }
}

// Two matching rules with p = 1/2 each: the first fires with 1/2, the second with 1/2 · 1/2, none
// with 1/4. <a> succeeds, <b> fails, nothing repeats: P(success) = (1/2) / (3/4).
TEST_CASE("Two matching rules of probability 1/2 fall through in file order", "[brute]") {
  ModelBuilder b;
  b.state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1"))
      .outcome("S0", "<a>", "S1", q("1"))
      .outcome("S0", "<b>", "fail", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1/2"))
      .act_rule("<x>", "*", {}, "<b>", q("1/2"));
  BruteForceOptions options;
  options.horizon = 2;
  auto r = brute_force(b.build(), options);
  CHECK(r.success == Q("2/3"));
  CHECK(r.failure == Q("1/3"));
  CHECK(r.success_within == std::vector<mpq_class>{0, Q("1/2"), Q("5/8")});
  CHECK(*r.expected_rounds == Q("4/3"));  // each round ends with probability 3/4
}

// IState(*, <x>, m1) = 1/2 falls through to IState(m0, <x>, m2) = 1; Act reads the state after the
// update: m1 does <a> (success), m2 does <b> (failure). A robot in m1 stays in m1.
TEST_CASE("IState rules fall through and Act sees the updated internal state", "[brute]") {
  ModelBuilder b;
  b.state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1"))
      .outcome("S0", "<a>", "S1", q("1"))
      .outcome("S0", "<b>", "fail", q("1"))
      .istate_rule("*", "<x>", "m1", q("1/2"))
      .istate_rule("m0", "<x>", "m2", q("1"))
      .act_rule("<x>", "m1", {}, "<a>", q("1"))
      .act_rule("<x>", "m2", {}, "<b>", q("1"));
  auto r = brute_force(b.build());
  CHECK(r.success == Q("1/2"));
  CHECK(r.failure == Q("1/2"));
  CHECK(*r.expected_rounds == 1);
}

// Both robots always do <a>, which reaches S1 with 1/3 and stays with 2/3: a round succeeds unless
// both draws stay, 1 − (2/3)², and nothing ever fails.
TEST_CASE("A stay outcome changes nothing and the next action is drawn in the same state", "[brute]") {
  ModelBuilder b;
  b.robots(2).state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1"))
      .outcome("S0", "<a>", "S1", q("1/3")).outcome("S0", "<a>", "stay", q("2/3"))
      .act_rule("<x>", "*", {}, "<a>", q("1"));
  BruteForceOptions options;
  options.horizon = 1;
  auto r = brute_force(b.build(), options);
  CHECK(r.success == 1);
  CHECK(r.success_within[1] == Q("5/9"));
  CHECK(*r.expected_rounds == Q("9/5"));
  CHECK(*r.expected_rounds_given_success == Q("9/5"));
}

// <a> reaches the terminal, <b> fails wherever it is applied. With one <a> and one <b>, <a> first
// (1/2) is a success and <b> is discarded: P(success) = 1/4 + 1/2 · 1/2. Were <b> applied after the
// success, it would be 1/4.
TEST_CASE("A success in the middle of a round discards the round's remaining actions", "[brute]") {
  ModelBuilder b;
  b.robots(2).state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1/2")).observe("S0", "<y>", q("1/2"))
      .outcome("S0", "<a>", "S1", q("1"))
      .outcome("S0", "<b>", "fail", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1"))
      .act_rule("<y>", "*", {}, "<b>", q("1"));
  auto r = brute_force(b.build());
  CHECK(r.success == Q("1/2"));
  CHECK(r.failure == Q("1/2"));
}

// Two robots both do <a>: the first moves S0 → S1, the second is applied in S1 (not in S0, where
// its robot observed) and moves S1 → S2. S1 is reached in the middle of round 1, never at a start.
TEST_CASE("States passed in the middle of a round are reached and actions apply in the current state", "[brute]") {
  ModelBuilder b;
  b.state("S0").state("S1").terminal("S2").edge("S0", "S1").edge("S1", "S2")
      .observe("S0", "<x>", q("1")).observe("S1", "<z>", q("1"))
      .outcome("S0", "<a>", "S1", q("1"))
      .outcome("S1", "<a>", "S2", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1"));
  const Model two = b.robots(2).build();
  auto r = brute_force(two);
  CHECK(r.success == 1);
  CHECK(*r.expected_rounds == 1);
  CHECK(r.reach[static_cast<std::size_t>(id(two, "S1"))] == 1);
  CHECK(r.system_states == 1);  // no round starts in S1
  // One robot: S1 observes <z>, on which no rule acts: stuck in S1, which was reached.
  const Model one = b.robots(1).build();
  auto alone = brute_force(one);
  CHECK(alone.stuck == 1);
  CHECK(alone.reach[static_cast<std::size_t>(id(one, "S1"))] == 1);
  CHECK(alone.reach[static_cast<std::size_t>(id(one, "S2"))] == 0);
}

TEST_CASE("An outcome to a task state that is not a child fails and does not reach it", "[brute]") {
  ModelBuilder b;
  b.state("S0").state("S1").terminal("S2").edge("S0", "S1").edge("S1", "S2")
      .observe("S0", "<x>", q("1")).observe("S1", "<x>", q("1"))
      .outcome("S0", "<a>", "S2", q("1/4")).outcome("S0", "<a>", "S1", q("3/4"))
      .outcome("S1", "<a>", "S2", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1"));
  const Model m = b.build();
  auto r = brute_force(m);
  CHECK(r.failure == Q("1/4"));
  CHECK(r.success == Q("3/4"));
  CHECK(r.reach[static_cast<std::size_t>(id(m, "S1"))] == Q("3/4"));
  CHECK(r.reach[static_cast<std::size_t>(id(m, "S2"))] == Q("3/4"));
}

TEST_CASE("An outcome to the state itself changes nothing, so a trial that only does it is stuck", "[brute]") {
  ModelBuilder b;
  b.state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1"))
      .outcome("S0", "<a>", "S0", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1"));
  auto r = brute_force(b.build());
  CHECK(r.stuck == 1);
  CHECK(r.failure == 0);
  CHECK_FALSE(r.expected_rounds.has_value());
  CHECK_FALSE(r.expected_rounds_given_success.has_value());
}

// <a> needs {c0, c1}; a robot sends at most one message, so it takes a robot on each of <x>, <y>
// and <z>: with three robots a round succeeds with 3!/3³ = 2/9; with two, never.
TEST_CASE("An Act rule that needs two messages needs two other senders", "[brute]") {
  ModelBuilder b;
  b.state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1/3")).observe("S0", "<y>", q("1/3")).observe("S0", "<z>", q("1/3"))
      .outcome("S0", "<a>", "S1", q("1"))
      .comm_rule("<x>", "c0", q("1")).comm_rule("<y>", "c1", q("1"))
      .act_rule("<z>", "*", {"c0", "c1"}, "<a>", q("1"));
  BruteForceOptions options;
  options.horizon = 1;
  auto three = brute_force(b.robots(3).build(), options);
  CHECK(three.success == 1);
  CHECK(three.success_within[1] == Q("2/9"));
  CHECK(*three.expected_rounds == Q("9/2"));
  CHECK(brute_force(b.robots(2).build()).stuck == 1);
}

TEST_CASE("Nothing observed matches no rule; unlisted stay keeps the state", "[brute]") {
  // S0 gives <x> with 1/4, else nothing; <a> is not listed in S0 and unlisted actions stay, so a
  // trial ends only through <b>, listed as a success.
  ModelBuilder b;
  b.unlisted(UnlistedPolicy::Stay).state("S0").terminal("S1").edge("S0", "S1")
      .observe("S0", "<x>", q("1/4"))
      .outcome("S0", "<b>", "S1", q("1"))
      .act_rule("<x>", "*", {}, "<a>", q("1/2"))
      .act_rule("<x>", "*", {}, "<b>", q("1"));
  auto r = brute_force(b.build());
  CHECK(r.success == 1);
  CHECK(*r.expected_rounds == 8);  // a round ends with 1/4 · 1/2
}

TEST_CASE("A terminal start succeeds in zero rounds", "[brute]") {
  ModelBuilder b;
  b.terminal("S0");
  b.act_rule("<x>", "*", {}, "<a>", q("1"));
  BruteForceOptions options;
  options.horizon = 2;
  auto r = brute_force(b.build(), options);
  CHECK(r.success == 1);
  CHECK(r.reach[0] == 1);
  CHECK(r.success_within == std::vector<mpq_class>{1, 1, 1});
  CHECK(*r.expected_rounds == 0);
}

TEST_CASE("One round's distribution sums to exactly 1 and records what it passed through", "[brute]") {
  const Model m = stateless(2);
  auto round = round_distribution(m, SystemState{id(m, "S0"), {0, 0}, {}});
  mpq_class total = 0, success = 0;
  for (const auto& [end, p] : round) {
    total += p;
    CHECK(end.reached[static_cast<std::size_t>(id(m, "S0"))] == 1);
    if (end.kind == RoundEnd::Kind::Success) success += p;
  }
  CHECK(total == 1);
  CHECK(success == Q("1/4"));
}

TEST_CASE("The brute force refuses models it cannot evaluate exactly or quickly", "[brute]") {
  SECTION("no controller") {
    Model m = stateless(1);
    m.controller.reset();
    CHECK_THROWS_AS(brute_force(m), InputError);
  }
  SECTION("an outcome distribution that does not sum to 1") {
    Model m = stateless(1);
    m.world.P.by_state[0][0].outcomes[0].p = q("0.9");
    CHECK_THROWS_AS(brute_force(m), InputError);
  }
  SECTION("too many system states") {
    BruteForceOptions options;
    options.max_states = 1;
    CHECK_THROWS_AS(brute_force(internal_state(2), options), LimitError);
  }
  SECTION("too many branches in one round") {
    BruteForceOptions options;
    options.max_branches = 10;
    CHECK_THROWS_AS(brute_force(stateless(4), options), LimitError);
  }
}

}  // namespace mrsc::test
