// analyze --parametric (verifier/analysis/Parametric.hpp): the rational function of P(success),
// evaluated exactly, equals the rational solver's P(success) on random models.
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {

AnalysisResult exact(const Model& m) {
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  return analyze(m, o);
}

}  // namespace

TEST_CASE("a RatFun chain without symbols solves to the rational solver's numbers", "[parametric]") {
  // The kernel, the builder and the elimination in RatFun against the mpq chain and SLIP_LU / the
  // topological rational solver: every probability is a constant, so both give the same rationals.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    const Model m = test::random_model(seed);
    const AnalysisResult a = exact(m);
    BuildOptions build;
    const AbsorbingChain<RatFun> chain = build_chain<RatFun>(m, build);
    REQUIRE(chain.size() == a.states);
    const ParametricSolution s = solve_parametric(chain, nullptr);
    REQUIRE(s.p_success.is_constant());
    CHECK(s.p_success.constant() == *a.p_success.exact);
    CHECK(s.p_failure.constant() == *a.p_failure.exact);
  }
}

namespace {

// A random model with two parameters a, b: some rule probabilities become expressions in them, and
// one listed distribution of two outcomes s·b, s·(1 − b) (s their old sum, so it still sums to 1).
Model parametrized(std::uint64_t seed, const mpq_class& a, const mpq_class& b) {
  test::RandomModelOptions options;
  options.robots = 2;  // GiNaC's gcds grow fast with the robots' multinomials: 4 robots take seconds a model
  Model m = test::random_model(seed, options);
  m.parameters = {Parameter{"a", a, mpq_class(1, 10), mpq_class(9, 10), SourceLoc{}, a}, Parameter{"b", b, mpq_class(1, 10), mpq_class(9, 10), SourceLoc{}, b}};
  const std::vector<std::string> names{"a", "b"};
  auto expression = [&](const std::string& text) {
    std::string why;
    auto e = Expression::parse(text, names, &why);
    REQUIRE(e);
    return Probability::from_expression(std::make_shared<const Expression>(*e), e->evaluate(std::vector<mpq_class>{a, b}));
  };
  static const char* const forms[] = {"a", "1 - a*b", "b/(1 + a)"};
  int k = 0;
  auto rules = [&](auto& list) {
    for (auto& r : list)
      if (k++ % 4 != 3) r.p = expression(forms[k % 3]);
  };
  rules(m.controller->istate);
  rules(m.controller->comm);
  rules(m.controller->act);
  bool done = false;
  for (auto& effects : m.world.P.by_state)
    for (auto& e : effects)
      if (!done && e.outcomes.size() >= 2 && !e.outcomes[0].p.is_zero() && !e.outcomes[1].p.is_zero()) {
        const std::string s = "(" + exact_text(e.outcomes[0].p.exact() + e.outcomes[1].p.exact()) + ")";
        e.outcomes[0].p = expression(s + " * b");
        e.outcomes[1].p = expression(s + " * (1 - b)");
        done = true;
      }
  return m;
}

}  // namespace

TEST_CASE("the rational function of P(success) equals the rational solver at random points, exactly", "[parametric]") {
  // The independent method: at each point the model's expressions are re-evaluated exactly
  // (set_parameter_values), the chain is built in mpq and solved by the rational solver.
  std::uint64_t state = 12345;
  auto next = [&](long below) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<long>((state >> 33) % static_cast<std::uint64_t>(below));
  };
  int symbolic = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    CAPTURE(seed);
    Model m = parametrized(seed, mpq_class(2, 7), mpq_class(3, 5));
    ParametricOptions o;
    o.parameters = {"b", "a"};  // any order: values are given in this order
    const ParametricResult f = parametric_analysis(m, o);  // checks itself at (2/7, 3/5)
    REQUIRE(f.checked);
    if (!f.p_success.is_constant()) ++symbolic;
    for (int trial = 0; trial < 3; ++trial) {
      const mpq_class a(1 + next(97), 101), b(1 + next(89), 97);
      CAPTURE(a.get_str(), b.get_str(), f.p_success.sympy());
      set_parameter_values(m, {a, b});
      const AnalysisResult r = exact(m);
      CHECK(f.p_success.evaluate(f.parameters, {b, a}) == *r.p_success.exact);
      CHECK(f.p_failure.evaluate(f.parameters, {b, a}) == *r.p_failure.exact);
    }
  }
  CHECK(symbolic >= 8);  // many random models succeed with probability 0 whatever a and b are
}

TEST_CASE("one free parameter keeps the other at its current value", "[parametric]") {
  Model m = parametrized(7, mpq_class(2, 7), mpq_class(3, 5));
  ParametricOptions o;
  o.parameters = {"a"};
  const ParametricResult f = parametric_analysis(m, o);
  for (const mpq_class& a : {mpq_class(1, 3), mpq_class(5, 11)}) {
    set_parameter_values(m, {a, mpq_class(3, 5)});
    CHECK(f.p_success.evaluate(f.parameters, {a}) == *exact(m).p_success.exact);
  }
}

TEST_CASE("the parametric analysis refuses unknown names, repeats and a probability at 0 or 1", "[parametric]") {
  Model m = parametrized(3, mpq_class(2, 7), mpq_class(3, 5));
  ParametricOptions o;
  o.parameters = {"c"};
  CHECK_THROWS_WITH(parametric_analysis(m, o), Catch::Contains("declares no parameter 'c'") && Catch::Contains("it declares a, b"));
  o.parameters = {"a", "a"};
  CHECK_THROWS_WITH(parametric_analysis(m, o), Catch::Contains("names 'a' twice"));
  set_parameter_values(m, {mpq_class(1), mpq_class(3, 5)});  // the rules written `a` are 1 here
  o.parameters = {"a"};
  CHECK_THROWS_WITH(parametric_analysis(m, o), Catch::Contains("is 1 at the current point"));
}

TEST_CASE("a probability identically constant in the free parameters is not refused; one that varies is", "[parametric]") {
  // (1 - a) + a is the number 1 as a function of a: it changes no transition whatever a is. But
  // (1 - a) + a*a is 1 only at a = 0 and a = 1, so at a = 1 it is refused like `a` itself.
  Model m;
  const std::vector<std::string> names{"a", "b"};
  auto rewrite_first_one = [&](const std::string& text) {
    // The first probability that is a literal 1 becomes `text` (an expression that is 1 there).
    std::string why;
    auto e = Expression::parse(text, names, &why);
    REQUIRE(e);
    bool done = false;
    for_each_probability(m, [&](Probability& p) {
      if (done || p.expression() || !p.is_one()) return;
      p = Probability::from_expression(std::make_shared<const Expression>(*e), mpq_class(1));
      done = true;
    });
    return done;
  };
  std::uint64_t seed = 1;  // the first random model with a literal 1 somewhere
  for (; seed <= 40; ++seed) {
    m = parametrized(seed, mpq_class(2, 7), mpq_class(3, 5));
    if (rewrite_first_one("(1 - a) + a")) break;
  }
  REQUIRE(seed <= 40);
  CAPTURE(seed);
  ParametricOptions o;
  o.parameters = {"a"};
  const ParametricResult f = parametric_analysis(m, o);  // not refused, and checked at the point
  REQUIRE(f.checked);
  for (const mpq_class& a : {mpq_class(1, 3), mpq_class(5, 11)}) {
    set_parameter_values(m, {a, mpq_class(3, 5)});
    CHECK(f.p_success.evaluate(f.parameters, {a}) == *exact(m).p_success.exact);
  }
  // Now a varying expression that is 1 where the model stands: refused, naming it.
  m = parametrized(seed, mpq_class(2, 7), mpq_class(3, 5));
  REQUIRE(rewrite_first_one("(1 - b) + b*b + a - a"));
  set_parameter_values(m, {mpq_class(2, 7), mpq_class(1)});
  o.parameters = {"b"};
  CHECK_THROWS_WITH(parametric_analysis(m, o), Catch::Contains("(1 - b) + b*b") && Catch::Contains("is 1 at the current point"));
  o.parameters = {"a"};  // as a function of a alone (b held at 1) it is the constant 1: not refused
  CHECK_NOTHROW(parametric_analysis(m, o));
}

TEST_CASE("a construction example's P(success) in place_flush equals the rational solver at random points", "[parametric]") {
  // The construction front end writes a placement that fails either way as
  // "(1 - place_flush) + place_flush": the number 1, so place_flush can be symbolic.
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/construction/task1-dact-nois-nocomm.yaml").model;
  m.robots = 2;
  for (const char* name : {"place_flush", "place_corner"}) {
    CAPTURE(name);
    ParametricOptions o;
    o.parameters = {name};
    REQUIRE_NOTHROW(parametric_analysis(m, o));
  }
  ParametricOptions o;
  o.parameters = {"place_flush"};
  const ParametricResult f = parametric_analysis(m, o);
  REQUIRE(f.checked);
  CHECK_FALSE(f.p_success.is_constant());
  const auto id = find_parameter(m, "place_flush");
  REQUIRE(id);
  std::uint64_t state = 777;
  for (int trial = 0; trial < 4; ++trial) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const mpq_class p(static_cast<long>(500 + (state >> 33) % 499), 1000);  // in [0.5, 0.999), inside the declared range
    CAPTURE(p.get_str());
    std::vector<mpq_class> point = current_point(m);
    point[static_cast<std::size_t>(*id)] = p;
    Model at = m;
    set_parameter_values(at, point);
    CHECK(f.p_success.evaluate(f.parameters, {p}) == *exact(at).p_success.exact);
    CHECK(f.p_failure.evaluate(f.parameters, {p}) == *exact(at).p_failure.exact);
  }
}

TEST_CASE("the sympy text of a rational function", "[parametric]") {
  RatFunParameters p{{"x", "y"}, {mpq_class(1, 2), mpq_class(1, 3)}, {0, 1}};
  RatFunScope scope(p);
  const RatFun x = RatFun::symbol(0), y = RatFun::symbol(1);
  const RatFun f = (x * x * mpq_class(3, 7) - y) / (x + 1);
  CHECK(f.evaluate(p, {mpq_class(1, 2), mpq_class(1, 3)}) == (mpq_class(3, 28) - mpq_class(1, 3)) / mpq_class(3, 2));
  const std::string s = f.sympy();
  CHECK(s.find("**2") != std::string::npos);
  CHECK(s.find('^') == std::string::npos);
  CHECK(f.prism().find("x*x") != std::string::npos);
  CHECK(f * (x + 1) / (x + 1) == f);
  CHECK(f - f == RatFun(0));
  CHECK((f - f).is_constant());
}
