// --explain: the split of P(failure) by (task state, rule), of P(stuck) by task state, and the
// failure paths all sum back to analyze's totals; on the aliasing example they are what a person
// finds by hand.
#include "parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "verifier/analysis/Analysis.hpp"
#include "verifier/analysis/Explain.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

TEST_CASE("explain splits P(failure) and P(stuck) exactly into analyze's totals on random models", "[explain]") {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    AnalysisResult r = analyze(m, {});
    ExplainOptions o;
    o.paths = 1000000;
    Explanation e = explain(m, o);
    CHECK(e.p_failure == Approx(r.p_failure.value).margin(1e-12));
    CHECK(e.p_stuck == Approx(r.p_stuck.value).margin(1e-12));
    double f = 0, by_state = 0, stuck = 0, paths = 0;
    for (const auto& x : e.failures) {
      f += x.p;
      CHECK(x.p_shared <= x.p + 1e-15);
      CHECK(x.p_after_move <= x.p + 1e-15);
    }
    for (const auto& [s, p] : e.failure_by_state) by_state += p;
    for (const auto& s : e.stuck) stuck += s.p;
    for (const auto& p : e.paths) paths += p.p;
    CHECK(f == Approx(r.p_failure.value).margin(1e-12));
    CHECK(by_state == Approx(r.p_failure.value).margin(1e-12));
    CHECK(stuck == Approx(r.p_stuck.value).margin(1e-12));
    REQUIRE(e.paths_complete);
    CHECK(paths == Approx(r.p_failure.value).margin(1e-12));
    for (std::size_t k = 1; k < e.paths.size(); ++k) CHECK(e.paths[k - 1].p >= e.paths[k].p);
  }
}

TEST_CASE("the stateless aliasing controller fails through <x> in S0, an observation S1 shares", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.robots = 1;
  Explanation e = explain(m, {});
  REQUIRE(e.failures.size() == 1);
  CHECK(m.state_name(e.failures[0].at) == "S0");
  CHECK(e.failures[0].rule == 1);  // Act(<x>, *, {}, <b>)
  CHECK(e.failures[0].p == Approx(0.5));
  REQUIRE(e.failures[0].shared_with.size() == 1);
  CHECK(m.state_name(e.failures[0].shared_with[0]) == "S1");
  REQUIRE(e.paths.size() == 1);
  CHECK(e.paths[0].steps.empty());
  CHECK(e.paths[0].p == Approx(0.5));
}

TEST_CASE("with two robots the failures after a mid-round move are attributed to the state entered", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.robots = 2;
  Explanation e = explain(m, {});
  // Both <a>: the second <a> is applied in S1 (unlisted: fail); that failure happens in S1 after the
  // move S0 -> S1 by rule 1, with probability 1/4.
  bool found = false;
  for (const auto& p : e.paths)
    if (p.steps.size() == 1 && m.state_name(p.steps[0].entered) == "S1" && m.state_name(p.at) == "S1" && p.rule == 0) {
      CHECK(p.p == Approx(0.25));
      found = true;
    }
  CHECK(found);
  // The same failure in the split: all of it after a move, none of it through aliasing (<y> occurs
  // only in S0, where the robot saw it); the S0 failure is all aliasing, none after a move.
  for (const auto& x : e.failures) {
    if (m.state_name(x.at) == "S1" && x.rule == 0) {
      CHECK(x.p == Approx(0.25));
      CHECK(x.p_after_move == Approx(0.25));
      CHECK(x.p_shared == 0.0);
    }
    if (m.state_name(x.at) == "S0" && x.rule == 1) {
      CHECK(x.p_shared == Approx(0.5));
      CHECK(x.p_after_move == 0.0);
    }
  }
}

TEST_CASE("a stuck controller's P(stuck) is attributed to the task state where it is stuck", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/communication.yaml").model;
  m.robots = 1;
  Explanation e = explain(m, {});
  REQUIRE(e.stuck.size() == 1);
  CHECK(m.state_name(e.stuck[0].state) == "S1");
  CHECK(e.stuck[0].p == Approx(1.0));
}
