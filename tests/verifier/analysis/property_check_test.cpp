// mrsc query's checker against three independent references: the brute force of properties (every
// robot, every order, the moments laid out from the text) on random models, analyze's own numbers
// (reach, P(success), E[rounds], horizon), and values derived by hand on the aliasing examples.
#include "mrsc/parse/ModelReader.hpp"
#include "support/BruteForceProperties.hpp"
#include "support/RandomModel.hpp"
#include "support/TestScale.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/PropertyCheck.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {

constexpr int kSeeds = test::random_cases(40);

Model example(const std::string& name, int robots) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/" + name).model;
  m.robots = robots;
  return m;
}

std::vector<Property> bound(const Model& m, const std::vector<std::string>& texts) {
  std::vector<Property> out;
  for (const auto& t : texts) {
    out.push_back(parse_property(t, "test"));
    bind_property(out.back(), m);
  }
  return out;
}

QueryResult run(const Model& m, const std::vector<Property>& props, solver::SolverKind kind = solver::SolverKind::Rational) {
  QueryOptions o;
  o.solver.kind = kind;
  return query(m, props, o);
}

// Properties over a random model's own names: two task states a and b, its start, a terminal, an
// internal state. Every operator, bounded and not, labels of every kind, counts, and the rounds reward.
std::vector<std::string> properties_for(const Model& m, std::uint64_t seed, bool counts) {
  const int n = m.state_count();
  const std::string a = m.state_name(static_cast<StateId>(seed % static_cast<std::uint64_t>(n)));
  const std::string b = m.state_name(static_cast<StateId>((seed / 3 + 1) % static_cast<std::uint64_t>(n)));
  const std::string s0 = m.state_name(m.task.start);
  const std::string t = m.state_name(m.task.terminals.front());
  if (counts) {
    const Controller& c = *m.controller;
    const std::string m0 = c.istates.name(c.initial);
    const std::string m1 = c.istates.name(c.istates.size() - 1);
    return {"P=? [ F n(" + m1 + ") >= 1 ]",
            "P=? [ n(" + m1 + ") = 0 U " + b + " ]",
            "P=? [ G (n(" + m0 + ") >= 1 | success | failure) ]",
            "P=? [ F<=3 n(" + m1 + ") > 1 & !" + a + " ]",
            "P=? [ n(" + m0 + ") != 0 U<=4 (failure | n(" + m1 + ") >= 1) ]",
            "R=? [ F n(" + m1 + ") >= 1 | success | failure | stuck ]",
            "R=? [ F n(" + m0 + ") < " + std::to_string(m.robots) + " ]"};
  }
  return {"P=? [ F success ]",
          "P=? [ F failure ]",
          "P=? [ F stuck ]",
          "P=? [ G !failure ]",
          "P=? [ F<=3 success ]",
          "P=? [ F<=2 " + a + " ]",
          "P=? [ !" + a + " U " + b + " ]",
          "P=? [ !" + a + " U<=3 " + b + " ]",
          "P=? [ G<=2 !" + a + " ]",
          "P=? [ G (" + s0 + " | !" + b + ") ]",
          "P=? [ " + a + " U failure ]",
          "P=? [ F (stuck & " + a + ") ]",
          "P=? [ F (failure & " + a + ") ]",
          "P=? [ !init U " + s0 + " ]",
          "P=? [ init U !init ]",
          "P=? [ F<=0 " + s0 + " ]",
          "P=? [ true U<=1 " + t + " ]",
          "P=? [ F<=4 (stuck | failure) ]",
          "P=? [ (" + a + " => !stuck) U<=5 success ]",
          "R=? [ F success | failure | stuck ]",
          "R=? [ F " + b + " ]",
          "R=? [ F success ]",
          "R=? [ F " + t + " | failure ]"};
}

void agree_with_brute_force(const Model& m, const std::vector<Property>& props) {
  std::vector<std::optional<mpq_class>> expected = test::brute_force_properties(m, props);
  QueryResult exact = run(m, props);
  QueryResult doubles = run(m, props, solver::SolverKind::Topological);
  for (std::size_t i = 0; i < props.size(); ++i) {
    INFO(to_string(props[i]));
    const PropertyValue& v = exact.values[i];
    REQUIRE(v.infinite == !expected[i].has_value());
    REQUIRE(doubles.values[i].infinite == v.infinite);
    if (!expected[i]) continue;
    CHECK(*v.value.exact == *expected[i]);
    CHECK(doubles.values[i].value.value == Approx(expected[i]->get_d()).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("every property agrees exactly with the brute force on 40 random models, lumped and per internal state", "[property][brute]") {
  int with_istates = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed << ", " << m.robots << " robots");
    agree_with_brute_force(m, bound(m, properties_for(m, seed, false)));
    if (m.controller->istates.size() > 1) {
      ++with_istates;
      agree_with_brute_force(m, bound(m, properties_for(m, seed, true)));
    }
  }
  CHECK(with_istates >= test::scaled_threshold(10, 40));  // the count predicates were exercised on models that have internal states
}

TEST_CASE("P=? [ F S ] is analyze's reach of every task state, P=? [ F success ] its P(success), exactly", "[property]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    std::vector<std::string> texts{"P=? [ F success ]", "P=? [ F failure ]", "P=? [ F stuck ]", "R=? [ F success | failure ]"};
    for (StateId s = 0; s < m.state_count(); ++s) texts.push_back("P=? [ F " + m.state_name(s) + " ]");
    auto props = bound(m, texts);
    AnalysisOptions ao;
    ao.solver.kind = solver::SolverKind::Rational;
    AnalysisResult a = analyze(m, ao);
    QueryResult q = run(m, props);
    CHECK(*q.values[0].value.exact == *a.p_success.exact);
    CHECK(*q.values[1].value.exact == *a.p_failure.exact);
    CHECK(*q.values[2].value.exact == *a.p_stuck.exact);
    REQUIRE(q.values[3].infinite == !a.expected_rounds.has_value());
    if (a.expected_rounds) CHECK(*q.values[3].value.exact == *a.expected_rounds->exact);
    for (StateId s = 0; s < m.state_count(); ++s) CHECK(*q.values[static_cast<std::size_t>(4 + s)].value.exact == *a.reach[static_cast<std::size_t>(s)].exact);
  }
}

TEST_CASE("P=? [ F<=K success ] is analyze's P(success within K rounds)", "[property]") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    AnalysisOptions ao;
    ao.horizon = 7;
    AnalysisResult a = analyze(m, ao);
    QueryResult q = run(m, bound(m, {"P=? [ F<=7 success ]", "P=? [ F<=7 failure ]"}), solver::SolverKind::Lu);
    CHECK(q.values[0].value.value == Approx(a.horizon->p_success.value).margin(1e-12));
    CHECK(q.values[1].value.value == Approx(a.horizon->p_failure.value).margin(1e-12));
  }
}

// docs/semantics.md's worked example, two robots: the trial ends in round 1. Both see <y> (1/4): S1
// is reached, then the second <a> fails in S1. One sees <y> (1/2): <b> first fails in S0, <b> second
// succeeds after S1. Both see <x> (1/4): failure in S0.
TEST_CASE("the semantics page's worked example gives the values derived by hand, S1 passed mid-round", "[property]") {
  Model m = example("stateless.yaml", 2);
  auto props = bound(m, {"P=? [ F S1 ]", "P=? [ F<=0 S1 ]", "P=? [ F<=1 S1 ]", "P=? [ !S1 U failure ]", "P=? [ !S1 U success ]",
                         "P=? [ G !failure ]", "R=? [ F success | failure ]", "R=? [ F success ]", "P=? [ S0 U S1 ]",
                         "P=? [ F (S1 & failure) ]", "P>=1/2 [ F S1 ]", "P>1/2 [ F S1 ]"});
  QueryResult q = run(m, props);
  CHECK(*q.values[0].value.exact == mpq_class(1, 2));
  CHECK(*q.values[1].value.exact == 0);
  CHECK(*q.values[2].value.exact == mpq_class(1, 2));
  CHECK(*q.values[3].value.exact == mpq_class(1, 2));  // both <x>, or <b> before <a>
  CHECK(*q.values[4].value.exact == 0);                // success always passes through S1
  CHECK(*q.values[5].value.exact == mpq_class(1, 4));
  CHECK(*q.values[6].value.exact == 1);
  CHECK(q.values[7].infinite);                         // success is missed with probability 3/4
  CHECK(*q.values[8].value.exact == mpq_class(1, 2));
  CHECK(*q.values[9].value.exact == mpq_class(1, 4));  // both <y>: the failure happens in S1
  CHECK(*q.values[10].verdict);
  CHECK_FALSE(*q.values[11].verdict);
}

// One robot, examples/aliasing/internal-state.yaml: in S0 it moves on at <y> (1/2 a round); in S1 it
// waits for <z> (1/2), which puts it in m1 for the next round, then for <x> (1/2). Three geometric
// waits of mean 2: E[rounds] = 6; S1 after 2 on average; m1 is held from the round after the <z>: 4.
TEST_CASE("one robot with internal state gives the rounds and bounded probabilities derived by hand", "[property]") {
  Model m = example("internal-state.yaml", 1);
  auto props = bound(m, {"R=? [ F success ]", "R=? [ F S1 ]", "R=? [ F n(m1) >= 1 ]", "P=? [ F<=2 S1 ]", "P=? [ F<=2 success ]",
                         "P=? [ F<=3 success ]", "P=? [ F success ]", "P=? [ n(m0) = 1 U S2 ]", "P=? [ G n(m1) = 0 ]",
                         "R<6 [ F success ]", "R<=6 [ F success ]"});
  for (auto kind : {solver::SolverKind::Rational, solver::SolverKind::Topological}) {
    const bool exact = kind == solver::SolverKind::Rational;
    QueryResult q = run(m, exact ? props : std::vector<Property>(props.begin(), props.begin() + 9), kind);
    INFO(solver::to_string(kind));
    CHECK(q.values[0].value.value == Approx(6).margin(1e-12));
    CHECK(q.values[1].value.value == Approx(2).margin(1e-12));
    CHECK(q.values[2].value.value == Approx(4).margin(1e-12));
    CHECK(q.values[3].value.value == Approx(0.75).margin(1e-15));
    CHECK(q.values[4].value.value == 0);
    CHECK(q.values[5].value.value == Approx(0.125).margin(1e-15));
    CHECK(q.values[6].value.value == Approx(1).margin(1e-12));
    CHECK(q.values[7].value.value == 0);  // S2 is entered by a robot in m1: n(m0) = 0 in that round
    CHECK(q.values[8].value.value == 0);
    if (exact) {
      CHECK_FALSE(*q.values[9].verdict);
      CHECK(*q.values[10].verdict);
    } else {
      // A double within 1e-9 of its bound: no verdict rather than a guess.
      CHECK_THROWS_WITH(run(m, {props[9]}, kind), Catch::Contains("use --solver rational for an exact verdict"));
    }
  }
}

TEST_CASE("a count predicate builds the chain per internal state, since lumping would merge the counted state", "[property]") {
  Model m = example("internal-state.yaml", 3);
  QueryResult q = run(m, bound(m, {"P=? [ F n(m1) >= 2 ]"}));
  CHECK(q.per_istate);
  CHECK_FALSE(q.lumped);
  QueryResult plain = run(m, bound(m, {"P=? [ F success ]"}));
  CHECK(*plain.values[0].value.exact == mpq_class(3, 7));  // the model file's hand value for 3 robots
}

TEST_CASE("a verdict that graph search decides is exact in doubles too", "[property]") {
  Model m = example("internal-state.yaml", 2);
  QueryResult q = run(m, bound(m, {"P>=1 [ F success | failure | stuck ]", "P<=0 [ F stuck ]"}), solver::SolverKind::Topological);
  CHECK(*q.values[0].verdict);
  CHECK(*q.values[1].verdict);
  CHECK(q.values[0].by_graph);
}

TEST_CASE("a condition P=? [ F phi {psi} ] agrees exactly with the brute force, which computes it by complements", "[property][brute][condition]") {
  int conditioned = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    const int n = m.state_count();
    const std::string a = m.state_name(static_cast<StateId>(seed % static_cast<std::uint64_t>(n)));
    const std::string b = m.state_name(static_cast<StateId>((seed / 3 + 1) % static_cast<std::uint64_t>(n)));
    // Only conditions that can hold: P(F psi) = 0 is undefined (the next test).
    std::vector<std::string> texts{"P=? [ F success {" + m.state_name(m.task.start) + "} ]"};
    for (const std::string& psi : {a, b, std::string("failure"), "(" + a + " | " + b + ")"})
      if (sgn(*test::brute_force_property(m, bound(m, {"P=? [ F " + psi + " ]"})[0])) > 0)
        for (const std::string& phi : {std::string("success"), b, "failure & " + a})
          texts.push_back("P=? [ F " + phi + " {" + psi + "} ]");
    conditioned += static_cast<int>(texts.size());
    agree_with_brute_force(m, bound(m, texts));
  }
  CHECK(conditioned >= test::scaled_threshold(100, 40));
}

TEST_CASE("conditions by hand on the stateless example: half of the trials that reach S1 succeed", "[property][condition]") {
  // docs/exact-analysis.md (checked with PRISM): P(F success) = 1/4, P(F S1) = 1/2, P(!S1 U failure) = 1/2.
  // Success passes S1, so P(F success | F S1) = (1/4)/(1/2) = 1/2; failure after S1 has 3/4 - 1/2 = 1/4,
  // so P(F failure | F S1) = 1/2; the start S0 holds at the first moment, so conditioning on it changes nothing.
  Model m = example("stateless.yaml", 2);
  auto props = bound(m, {"P=? [ F success {S1} ]", "P=? [ F failure {S1} ]", "P=? [ F success {S0} ]", "P>0.4 [ F success {S1} ]"});
  QueryResult q = run(m, props);
  CHECK(*q.values[0].value.exact == mpq_class(1, 2));
  CHECK(*q.values[1].value.exact == mpq_class(1, 2));
  CHECK(*q.values[2].value.exact == mpq_class(1, 4));
  CHECK(q.values[3].verdict == true);
  CHECK(to_string(props[0]) == "P=? [ F success {S1} ]");
  QueryResult d = run(m, props, solver::SolverKind::Topological);
  CHECK(d.values[0].value.value == Approx(0.5).margin(1e-12));
}

TEST_CASE("a condition that cannot hold is an error, and one after anything but an unbounded F is refused with its column", "[property][condition]") {
  Model m = example("stateless.yaml", 2);
  CHECK_THROWS_WITH(run(m, bound(m, {"P=? [ F success {false} ]"})), Catch::Contains("the condition has probability 0"));
  CHECK_THROWS_WITH(parse_property("P=? [ F<=3 success {S1} ]", "p"), Catch::Contains("p:1:20") && Catch::Contains("a condition {psi} follows an unbounded F only"));
  CHECK_THROWS_WITH(parse_property("P=? [ S0 U success {S1} ]", "p"), Catch::Contains("follows an unbounded F only"));
  CHECK_THROWS_WITH(parse_property("R=? [ F success {S1} ]", "p"), Catch::Contains("follows an unbounded F only"));
  CHECK_THROWS_WITH(parse_property("P=? [ F success {S1 ]", "p"), Catch::Contains("'}' to close the condition"));
}

namespace {

// sent(c) properties over a random model's first and last messages (one may be needed by no Act
// rule: the chain must record it anyway), with task states, ends, stuck, counts and bounds.
std::vector<std::string> sent_properties_for(const Model& m, std::uint64_t seed) {
  const Controller& c = *m.controller;
  const std::string c0 = c.messages.name(0), c1 = c.messages.name(c.messages.size() - 1);
  const int n = m.state_count();
  const std::string a = m.state_name(static_cast<StateId>(seed % static_cast<std::uint64_t>(n)));
  const std::string b = m.state_name(static_cast<StateId>((seed / 3 + 1) % static_cast<std::uint64_t>(n)));
  return {"P=? [ F sent(" + c0 + ") ]",
          "P=? [ F sent(" + c1 + ") ]",
          "P=? [ !sent(" + c0 + ") U success ]",
          "P=? [ F (sent(" + c0 + ") & " + a + ") ]",
          "P=? [ F (success & sent(" + c1 + ")) ]",
          "P=? [ F (failure & !sent(" + c0 + ")) ]",
          "P=? [ G (sent(" + c1 + ") => !" + b + ") ]",
          "P=? [ F<=3 (sent(" + c0 + ") & sent(" + c1 + ")) ]",
          "P=? [ sent(" + c0 + ") | init U<=4 " + b + " ]",
          "P=? [ F (stuck & !sent(" + c1 + ")) ]",
          "R=? [ F sent(" + c0 + ") | success | failure | stuck ]"};
}

}  // namespace

TEST_CASE("sent(c) agrees exactly with the brute force on 40 random models, which records Cr robot by robot", "[property][brute][sent]") {
  int with_messages = 0, sent_positive = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    if (m.controller->messages.size() == 0) continue;
    ++with_messages;
    INFO("seed " << seed << ", " << m.robots << " robots");
    const auto props = bound(m, sent_properties_for(m, seed));
    agree_with_brute_force(m, props);
    if (sgn(*test::brute_force_property(m, props[0])) > 0) ++sent_positive;
    if (m.controller->istates.size() > 1) {  // with counts: the chain per internal state and per message sent
      const std::string m1 = m.controller->istates.name(m.controller->istates.size() - 1);
      agree_with_brute_force(m, bound(m, {"P=? [ F (n(" + m1 + ") >= 1 & sent(" + m.controller->messages.name(0) + ")) ]"}));
    }
  }
  CHECK(with_messages >= test::scaled_threshold(10, 40));
  CHECK(sent_positive >= test::scaled_threshold(5, 40));  // messages were really sent, not only asked about
}

TEST_CASE("asking about sent(c) changes no other property's value: the chain is split, not changed", "[property][sent]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    if (m.controller->messages.size() == 0) continue;
    INFO("seed " << seed);
    const std::vector<std::string> plain = properties_for(m, seed, false);
    std::vector<std::string> with = plain;
    with.push_back("P=? [ F sent(" + m.controller->messages.name(0) + ") ]");
    QueryResult alone = run(m, bound(m, plain));
    QueryResult together = run(m, bound(m, with));
    CHECK(together.states >= alone.states);
    for (std::size_t i = 0; i < plain.size(); ++i) {
      INFO(plain[i]);
      CHECK(alone.values[i].infinite == together.values[i].infinite);
      if (!alone.values[i].infinite) CHECK(*alone.values[i].value.exact == *together.values[i].value.exact);
    }
  }
}

TEST_CASE("sent(c) by hand on the communication example: S2 is never entered unless c0 was sent that round", "[property][sent]") {
  // 3 robots (the model file's 3/7). From S1 each round sends c0 unless all three see <x> (1/8); it
  // succeeds unless all see <x> or all see <z> (6/8), and all <z> sends c0 without moving (1/8).
  // So from S1: P(F (sent(c0) & S1)) = (1/8)/(7/8) = 1/7, P(!sent(c0) U S2) = 6/7. The trial goes on
  // from S1 with 3/7 (exactly one robot acts in S0), and nothing is sent in S0 (no robot sees <z>).
  Model m = example("communication.yaml", 3);
  auto props = bound(m, {"P=? [ F success ]", "P=? [ F (sent(c0) & S1) ]", "P=? [ !sent(c0) U S2 ]", "P=? [ F (success & !sent(c0)) ]",
                         "P=? [ F (S0 & sent(c0)) ]"});
  QueryResult q = run(m, props);
  CHECK(*q.values[0].value.exact == mpq_class(3, 7));
  CHECK(*q.values[1].value.exact == mpq_class(3, 49));
  CHECK(*q.values[2].value.exact == mpq_class(18, 49));
  CHECK(*q.values[3].value.exact == 0);
  CHECK(*q.values[4].value.exact == 0);
  QueryResult d = run(m, props, solver::SolverKind::Topological);
  CHECK(d.values[2].value.value == Approx(18.0 / 49).margin(1e-12));
}

TEST_CASE("stuck does not look at what the round sent: a mid-round moment is stuck when every course through it is", "[property][sent]") {
  // Two robots in S0 both act (S0 -> S1 -> S2 in one round); one that sees <z> becomes dead, one that
  // sees <x> sends c. With no c sent (both saw <z>, 1/4) the trial is stuck from S2 on. Told apart by
  // sent, that course's S1 would be stuck mid-round already; by the definition of stuck it is not
  // (the other courses through S1 go on), so !stuck U S2 holds surely, with or without sent(c) asked.
  Model m = read_model_string(R"(format: mrsc/1
name: "stuck is told without sent"
robots: 2
world:
  unlisted: fail
  states:
    S0:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<y>": 1}
      act:
        "<a>": {S2: 1}
    S2:
      observe: {"<y>": 1}
      act:
        "<b>": {T: 1}
task:
  start: S0
  terminal: [T]
  edges: [[S0, S1], [S1, S2], [S2, T]]
controller:
  class: DAct-IS-Comm
  initial: m0
  istate:
    - "IState(m0, <z>, dead) = 1"
  comm:
    - "Comm(<x>, c) = 1"
  act:
    - "Act(<x>, *, {}, <a>) = 1"
    - "Act(<z>, *, {}, <a>) = 1"
    - "Act(<y>, m0, {}, <b>) = 1"
)").model;
  QueryResult plain = run(m, bound(m, {"P=? [ !stuck U S2 ]", "P=? [ F stuck ]"}));
  QueryResult with = run(m, bound(m, {"P=? [ !stuck U S2 ]", "P=? [ F stuck ]", "P=? [ F sent(c) ]", "P=? [ F (stuck & !sent(c)) ]"}));
  CHECK(*plain.values[0].value.exact == 1);
  CHECK(*with.values[0].value.exact == 1);
  CHECK(*with.values[1].value.exact == mpq_class(1, 4));
  CHECK(*with.values[2].value.exact == mpq_class(3, 4));
  CHECK(*with.values[3].value.exact == mpq_class(1, 4));
  const auto props = bound(m, {"P=? [ !stuck U S2 ]", "P=? [ F (stuck & !sent(c)) ]", "P=? [ F (S1 & !sent(c)) ]"});
  const auto brute = test::brute_force_properties(m, props);
  QueryResult q = run(m, props);
  for (std::size_t i = 0; i < props.size(); ++i) CHECK(*q.values[i].value.exact == *brute[i]);
}
