// The hand-computed values of docs/semantics.md and the foundation issue come out exactly, and the
// closed forms N/(2^N - 1) (internal state) and 1/4 for N >= 2 (stateless) hold far beyond them.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {

Model example(const char* name, int robots) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/" + name).model;
  m.robots = robots;
  return m;
}

AnalysisResult exact(const Model& m) {
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  return analyze(m, o);
}

AnalysisResult with(const Model& m, solver::SolverKind k) {
  AnalysisOptions o;
  o.solver.kind = k;
  o.horizon = 25;
  return analyze(m, o);
}

}  // namespace

TEST_CASE("the stateless aliasing controller succeeds with exactly 1/2 alone and 1/4 in a group", "[analysis]") {
  CHECK(*exact(example("stateless.yaml", 1)).p_success.exact == mpq_class(1, 2));
  CHECK(*exact(example("stateless.yaml", 2)).p_success.exact == mpq_class(1, 4));
  // With N >= 2 every robot acts in S0 and success needs the first applied action to be <a> and the
  // second <b>: 1/2 * 1/2, whatever N is. N = 1000 exercises the O(N) walk.
  for (int n : {3, 7, 1000}) CHECK(*exact(example("stateless.yaml", n)).p_success.exact == mpq_class(1, 4));
}

TEST_CASE("the internal-state controller succeeds with exactly N / (2^N - 1)", "[analysis]") {
  for (int n = 1; n <= 9; ++n) {
    INFO("N = " << n);
    mpq_class expected(n, (1 << n) - 1);
    expected.canonicalize();
    AnalysisResult r = exact(example("internal-state.yaml", n));
    CHECK(*r.p_success.exact == expected);
    CHECK(*r.p_stuck.exact == 0);
    CHECK(r.expected_rounds.has_value());
  }
  CHECK(*exact(example("internal-state.yaml", 3)).p_success.exact == mpq_class(3, 7));
}

TEST_CASE("the communication controller is stuck alone and succeeds with 2/3 and 3/7", "[analysis]") {
  AnalysisResult one = exact(example("communication.yaml", 1));
  CHECK(*one.p_stuck.exact == 1);
  CHECK(*one.p_success.exact == 0);
  CHECK_FALSE(one.expected_rounds.has_value());  // infinite
  CHECK_FALSE(one.expected_rounds_success.has_value());
  CHECK(one.stuck_states > 0);
  CHECK(*exact(example("communication.yaml", 2)).p_success.exact == mpq_class(2, 3));
  CHECK(*exact(example("communication.yaml", 3)).p_success.exact == mpq_class(3, 7));
}

TEST_CASE("the worked example's reach and rounds: one robot reaches S1 with 1/2 and takes 2 rounds", "[analysis]") {
  AnalysisResult r = exact(example("stateless.yaml", 1));
  CHECK(*r.reach[0].exact == 1);
  CHECK(*r.reach[1].exact == mpq_class(1, 2));
  CHECK(*r.reach[2].exact == mpq_class(1, 2));
  CHECK(*r.expected_rounds->exact == 2);
  CHECK(*r.expected_rounds_success->exact == 3);
}

TEST_CASE("the four solvers agree to 1e-10 and the double ones agree with the rational one to 1e-12", "[analysis]") {
  for (const char* f : {"stateless.yaml", "internal-state.yaml", "communication.yaml"})
    for (int n : {1, 2, 3, 5}) {
      INFO(f << " N = " << n);
      Model m = example(f, n);
      AnalysisResult q = with(m, solver::SolverKind::Rational);
      for (auto k : {solver::SolverKind::Topological, solver::SolverKind::Lu, solver::SolverKind::Iterative}) {
        AnalysisResult d = with(m, k);
        double tol = k == solver::SolverKind::Iterative ? 1e-10 : 1e-12;
        CHECK(d.p_success.value == Approx(q.p_success.value).margin(tol));
        CHECK(d.p_failure.value == Approx(q.p_failure.value).margin(tol));
        CHECK(d.p_stuck.value == Approx(q.p_stuck.value).margin(tol));
        for (std::size_t s = 0; s < q.reach.size(); ++s) CHECK(d.reach[s].value == Approx(q.reach[s].value).margin(tol));
        CHECK(d.horizon->p_success.value == Approx(q.horizon->p_success.value).margin(1e-12));
        CHECK(d.residual <= 1e-9);
      }
    }
}

TEST_CASE("the rational solver refuses distributions that are not exact", "[analysis]") {
  Model m = example("stateless.yaml", 2);
  m.world.P.by_state[0][0].outcomes[0].p = Probability(mpq_class(999999999, 1000000000));
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  CHECK_THROWS_WITH(analyze(m, o), Catch::Contains("the rational solver needs exact probabilities: the outcomes of <a> in state 'S0' sum to 0.999999999"));
}

TEST_CASE("a double analysis whose probabilities underflow says so, and one that does not, does not", "[analysis][underflow]") {
  // Task 1's stateless controller (Table 5.1): with 1000 robots the chance that no robot misplaces a
  // brick is far below 1e-308, so P(success) is 0 in doubles while it is positive (the rational
  // solver's fraction has about 30 000 digits).
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/construction/task1-dact-nois-nocomm.yaml").model;
  m.robots = 1000;
  AnalysisResult many = analyze(m, {});
  CHECK(many.p_success.value == 0.0);
  CHECK(many.underflow);
  m.robots = 8;
  AnalysisResult few = analyze(m, {});
  CHECK(few.p_success.value > 0.0);
  CHECK_FALSE(few.underflow);
}
