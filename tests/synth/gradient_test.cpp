// The gradient optimizer of method 4: its objective's gradient against finite differences, and its
// optimum against a fine grid search on a two-parameter model.
#include <catch2/catch.hpp>

#include "synth/Fixtures.hpp"
#include "synth/Grid.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/PActGradient.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <cmath>

using namespace mrsc;
using namespace mrsc::synth;
using mrsc::test::aliasing_world;

namespace {

std::vector<ActRule> rules_of(const Model& m) { return baseline_rules(m, {}, nullptr); }

// Central differences of the point's log objective and constraint.
void check_against_differences(const Model& m, const Objective& obj, const std::vector<double>& theta) {
  const auto rules = rules_of(m);
  const GradientPoint p = gradient_point(m, rules, theta, obj, 1'000'000);
  REQUIRE(p.objective > 0);
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const double h = 1e-6;
    std::vector<double> up = theta, down = theta;
    up[i] += h;
    down[i] -= h;
    const GradientPoint a = gradient_point(m, rules, up, obj, 1'000'000), b = gradient_point(m, rules, down, obj, 1'000'000);
    const double fd = (a.log_objective - b.log_objective) / (2 * h);
    CHECK(p.d_log[i] == Approx(fd).epsilon(1e-5).margin(1e-7));
    const double fdo = (a.objective - b.objective) / (2 * h);
    CHECK(p.d_objective[i] == Approx(fdo).epsilon(1e-5).margin(1e-9));
    if (obj.max_expected_rounds) {
      const double fdc = (a.constraint - b.constraint) / (2 * h);
      CHECK(p.d_constraint[i] == Approx(fdc).epsilon(1e-5).margin(1e-9));
    }
  }
}

}  // namespace

TEST_CASE("the gradient of the optimizer's objective agrees with finite differences", "[synth][gradient]") {
  const Model m = aliasing_world(2);
  Objective success;
  check_against_differences(m, success, {0.7, 0.3});
  check_against_differences(m, success, {0.2, 0.05});
  Objective within;
  within.kind = Objective::Kind::Within;
  within.horizon = 12;
  check_against_differences(m, within, {0.6, 0.4});
  Objective constrained;
  constrained.max_expected_rounds = 10;
  check_against_differences(m, constrained, {0.5, 0.5});
}

namespace {

SynthOptions gradient(Objective objective = {}) {
  SynthOptions o;
  o.method = Method::PActNoISNoComm;
  o.optimizer = Optimizer::Gradient;
  o.objective = objective;
  return o;
}

}  // namespace

TEST_CASE("the gradient optimizer reaches the optimum a grid search finds", "[synth][gradient]") {
  // A 41 x 41 grid here; the 101 x 101 one is in gradient_grid_test.cpp (label slow).
  test::check_against_grid(aliasing_world(2), 40);
}

TEST_CASE("the gradient optimizer beats the baseline and the genetic algorithm on the aliasing example", "[synth][gradient]") {
  const Model m = aliasing_world(2);
  const double grad = test::objective_fitness(synthesize(m, gradient()).model, Objective{});
  SynthOptions ga = gradient();
  ga.optimizer = Optimizer::Genetic;
  const double genetic = test::objective_fitness(synthesize(m, ga).model, Objective{});
  CHECK(grad > 0.25);
  CHECK(grad >= genetic);
}

TEST_CASE("the gradient optimizer keeps every rule positive unless the lower bound is 0", "[synth][gradient]") {
  const Model m = aliasing_world(2);
  SynthOptions o = gradient();
  const SynthesisResult r = synthesize(m, o);
  for (const auto& rule : r.model.controller->act) CHECK(rule.p.exact() >= mpq_class(1, 10000));
  o.gradient.lower = 0.0;
  o.gradient.starts = 2;
  const SynthesisResult z = synthesize(m, o);
  CHECK(z.model.controller->act.size() == 2);  // a rule the optimizer switched off stays, with p = 0
}

TEST_CASE("the gradient optimizer needs the exact evaluator", "[synth][gradient]") {
  SynthOptions o = gradient();
  o.evaluator.kind = EvaluatorKind::MonteCarlo;
  CHECK_THROWS_AS(synthesize(aliasing_world(2), o), InputError);
}
