// Guaranteed bounds (verifier/analysis/Bounds.hpp): the interval chain's IMC bounds enclose the exact
// values (P(success), P(failure), E[rounds]) on random models, and branch and bound finds the extremes of
// functions whose extremes are known.
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Bounds.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "support/RandomModel.hpp"
#include "support/TestScale.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace mrsc;

TEST_CASE("the interval chain of a model without parameters encloses its exact P(success), P(failure), E[rounds] tightly", "[analysis][bounds]") {
  const int n = test::random_cases(60);
  int with_loops = 0, stuck = 0;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(n); ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed << ", " << m.robots << " robots");
    AnalysisOptions o;
    o.solver.kind = solver::SolverKind::Rational;
    const AnalysisResult exact = analyze(m, o);
    const ChainBounds b = interval_chain_bounds(m, ParameterBox{}, BuildOptions{});
    const double s = exact.p_success.exact->get_d(), f = exact.p_failure.exact->get_d();
    CHECK(b.success.low <= s);
    CHECK(s <= b.success.high);
    CHECK(b.failure.low <= f);
    CHECK(f <= b.failure.high);
    // Intervals of width an ulp or so around every probability: the relaxation is nearly exact.
    CHECK(b.success.high - b.success.low <= 1e-9);
    CHECK(b.failure.high - b.failure.low <= 1e-9);
    // E[rounds]: infinite on both sides exactly when P(stuck) > 0 (the structure is the same at every
    // point of an empty box), else a narrow enclosure of the rational value.
    if (exact.expected_rounds) {
      const double e = exact.expected_rounds->exact->get_d();
      CHECK(b.rounds.low <= e);
      CHECK(e <= b.rounds.high);
      CHECK(b.rounds.high - b.rounds.low <= 1e-9 * std::max(1.0, e));
    } else {
      CHECK(std::isinf(b.rounds.low));
      CHECK(std::isinf(b.rounds.high));
      ++stuck;
    }
    if (exact.states > 1) ++with_loops;
  }
  CHECK(with_loops > test::scaled_threshold(20, 60));
  CHECK(stuck > 0);
  CHECK(stuck < n);
}

TEST_CASE("branch and bound brackets the extremes of a function over a box", "[analysis][bounds]") {
  // f(x, y) = 0.5 + 0.3 sin(3x) cos(2y) on [0, 1] x [-1, 1]; |df/dx| <= 0.9, |df/dy| <= 0.6, so
  // f(c) +- (0.9 rx + 0.6 ry) encloses f on a box of half-widths rx, ry. Its min and max on the box
  // are at interior or edge points found by a fine grid (with the Lipschitz margin).
  auto f = [](const std::vector<double>& p) { return 0.5 + 0.3 * std::sin(3 * p[0]) * std::cos(2 * p[1]); };
  BoxProblem problem;
  // E[rounds] = 10 + 50 f, refined by the second pass relative to its value.
  problem.exact = [&](const std::vector<double>& p) { return BoxValue{f(p), 1 - f(p), 10 + 50 * f(p)}; };
  problem.enclose = [&](const ParameterBox& b) {
    const std::vector<double> c = {0.5 * (b.low[0] + b.high[0]), 0.5 * (b.low[1] + b.high[1])};
    const double r = 0.9 * 0.5 * (b.high[0] - b.low[0]) + 0.6 * 0.5 * (b.high[1] - b.low[1]) + 1e-12;
    ChainBounds out;
    out.success = {f(c) - r, f(c) + r};
    out.failure = {1 - f(c) - r, 1 - f(c) + r};
    out.rounds = {10 + 50 * (f(c) - r), 10 + 50 * (f(c) + r)};
    return out;
  };
  ParameterBox box{{0.0, -1.0}, {1.0, 1.0}, {}};
  BoxBoundsOptions o;
  o.gap = 1e-3;
  o.rounds_gap = 1e-3;
  const BoxBoundsResult r = bound_over_box(problem, box, o);
  REQUIRE(r.reached);
  double lo = 1, hi = 0;
  const int grid = 400;
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; j <= grid; ++j) {
      const double v = f({double(i) / grid, -1.0 + 2.0 * j / grid});
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const double margin = 0.9 * 0.5 / grid + 0.6 * 1.0 / grid;  // the grid misses the extremes by at most this
  CHECK(r.success.low <= lo);
  CHECK(r.success.high >= hi);
  CHECK(r.success.low >= lo - margin - o.gap);
  CHECK(r.worst.p_success - r.success.low <= o.gap);
  CHECK(r.success.high - r.best.p_success <= o.gap);
  CHECK(r.worst.p_success == f(r.worst.point));
  CHECK(r.success.low <= r.success.high);
  CHECK(r.boxes > 1);
  // The second pass: E[rounds]'s bounds bracket its grid extremes, to the gap relative.
  REQUIRE(r.rounds_reached);
  CHECK(r.rounds_boxes > 0);
  CHECK(r.rounds.low <= 10 + 50 * lo);
  CHECK(r.rounds.high >= 10 + 50 * hi);
  CHECK(r.rounds_lowest.expected_rounds - r.rounds.low <= o.gap * r.rounds_lowest.expected_rounds);
  CHECK(r.rounds.high - r.rounds_highest.expected_rounds <= o.gap * r.rounds_highest.expected_rounds);
  CHECK(r.rounds.low >= 10 + 50 * (lo - margin) - o.gap * 60);
}

namespace {

// E[rounds] at a point of the box (infinite when P(stuck) > 0 there) lies in the box's bounds; the
// point's value is a double analysis, accurate to its residual check.
void check_rounds(const BoxBoundsResult& r, double e) {
  INFO("E[rounds] " << e << " in [" << r.rounds.low << ", " << r.rounds.high << "]");
  CHECK(r.rounds.low <= e * (1 + 1e-9));
  CHECK(e <= r.rounds.high * (1 + 1e-9));
  if (std::isinf(r.rounds.low)) CHECK(std::isinf(e));
}

// Sound extremes of E[rounds] found at evaluated points, and the second pass's gap when reached.
void check_rounds_search(const BoxBoundsResult& r, double gap, int& refined) {
  CHECK(r.rounds.low <= r.rounds_lowest.expected_rounds * (1 + 1e-9));
  CHECK(r.rounds_highest.expected_rounds <= r.rounds.high * (1 + 1e-9));
  if (r.rounds_reached && !std::isinf(r.rounds.high)) {
    CHECK((r.rounds_lowest.expected_rounds - r.rounds.low) <= gap * std::max(1.0, r.rounds_lowest.expected_rounds) * (1 + 1e-9));
    CHECK((r.rounds.high - r.rounds_highest.expected_rounds) <= gap * std::max(1.0, r.rounds_highest.expected_rounds) * (1 + 1e-9));
    ++refined;
  }
}

// Up to two rules with 0 < p < 1 (or any rule, when there are none) of a random model.
std::vector<RuleRef> pick_rules(const Model& m, std::mt19937& g) {
  std::vector<RuleRef> all;
  const Controller& c = *m.controller;
  for (int i = 0; i < static_cast<int>(c.act.size()); ++i) all.push_back({RuleRef::Kind::Act, i});
  for (int i = 0; i < static_cast<int>(c.istate.size()); ++i) all.push_back({RuleRef::Kind::IState, i});
  for (int i = 0; i < static_cast<int>(c.comm.size()); ++i) all.push_back({RuleRef::Kind::Comm, i});
  std::shuffle(all.begin(), all.end(), g);
  if (all.size() > 2) all.resize(std::uniform_int_distribution<std::size_t>(1, 2)(g));
  return all;
}

double rule_p(const Model& m, const RuleRef& r) {
  const Controller& c = *m.controller;
  const auto i = static_cast<std::size_t>(r.index);
  return r.kind == RuleRef::Kind::Act ? c.act[i].p.value() : r.kind == RuleRef::Kind::IState ? c.istate[i].p.value() : c.comm[i].p.value();
}

}  // namespace

TEST_CASE("bounds over a box of rule probabilities contain the exact value at random points of the box", "[analysis][bounds]") {
  const int n = test::random_cases(40);
  std::mt19937 g(11);
  int proper = 0, refined = 0;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(n); ++seed) {
    Model m = test::random_model(1000 + seed);
    const std::vector<RuleRef> rules = pick_rules(m, g);
    if (rules.empty()) continue;
    INFO("seed " << 1000 + seed << ", " << m.robots << " robots, " << rules.size() << " parameters");
    ParameterBox box;
    for (const RuleRef& r : rules) {
      const double p = rule_p(m, r), w = std::uniform_real_distribution<double>(0.02, 0.3)(g);
      box.low.push_back(std::max(0.0, p - w));
      box.high.push_back(std::min(1.0, p + w));
    }
    AnalysisOptions o;
    const BoxProblem problem = rule_box_problem(m, rules, o);
    BoxBoundsOptions bo;
    bo.gap = 1e-3;
    bo.max_boxes = 400;
    bo.max_rounds_boxes = 100;
    bo.rounds_gap = 1e-3;
    const BoxBoundsResult r = bound_over_box(problem, box, bo);
    CHECK(r.success.low <= r.success.high);
    CHECK(r.success.low <= r.worst.p_success + 1e-12);  // a point's value is a double analysis (rounding)
    CHECK(r.best.p_success <= r.success.high + 1e-12);
    if (r.reached) {
      CHECK(r.worst.p_success - r.success.low <= bo.gap);
      ++proper;
    }
    check_rounds_search(r, bo.gap, refined);
    for (int k = 0; k < 20; ++k) {
      std::vector<double> point;
      for (std::size_t d = 0; d < rules.size(); ++d) point.push_back(std::uniform_real_distribution<double>(box.low[d], box.high[d])(g));
      const BoxValue v = problem.exact(point);
      CHECK(r.success.low <= v.p_success + 1e-12);
      CHECK(v.p_success <= r.success.high + 1e-12);
      CHECK(r.failure.low <= v.p_failure + 1e-12);
      CHECK(v.p_failure <= r.failure.high + 1e-12);
      check_rounds(r, v.expected_rounds);
    }
  }
  CHECK(proper > test::scaled_threshold(20, 40));
  CHECK(refined > test::scaled_threshold(10, 40));
}

namespace {

Probability expr(const std::string& text, const std::vector<std::string>& names) {
  std::string why;
  auto e = Expression::parse(text, names, &why);
  REQUIRE(e);
  return Probability::from_expression(std::make_shared<const Expression>(*e), mpq_class(0));
}

// A random model with two named parameters: a rule's probability is `a`, and the shift `d` moves
// probability between two observations of a task state and between two outcomes of an action (so
// every distribution still sums to 1 at every point). Returns false when the model has no room.
bool add_parameters(Model& m, double a0, std::mt19937& g) {
  const std::vector<std::string> names = {"a", "d"};
  Controller& c = *m.controller;
  if (c.act.empty()) return false;
  c.act[std::uniform_int_distribution<std::size_t>(0, c.act.size() - 1)(g)].p = expr("a", names);
  int shifted = 0;
  auto shift = [&](Probability& x, Probability& y) {
    if (x.value() < 0.06 || y.value() < 0.06) return;
    x = expr(exact_text(x.exact()) + " + d", names);
    y = expr(exact_text(y.exact()) + " - d", names);
    ++shifted;
  };
  for (auto& weights : m.world.O.by_state)
    if (weights.size() >= 2 && shifted == 0) shift(weights[0].p, weights[1].p);
  for (auto& effects : m.world.P.by_state)
    for (auto& e : effects)
      if (e.outcomes.size() >= 2 && shifted < 2) shift(e.outcomes[0].p, e.outcomes[1].p);
  m.parameters.push_back(Parameter{"a", mpq_class(a0), {}, {}, {}, mpq_class(a0)});
  m.parameters.push_back(Parameter{"d", mpq_class(0), {}, {}, {}, mpq_class(0)});
  set_parameter_values(m, nominal_point(m));
  return true;
}

}  // namespace

TEST_CASE("bounds over a box of named parameters contain the exact value at random points of the box", "[analysis][bounds]") {
  const int n = test::random_cases(40);
  std::mt19937 g(5);
  int proper = 0, used = 0, refined = 0;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(n); ++seed) {
    Model m = test::random_model(2000 + seed);
    const double a0 = std::uniform_real_distribution<double>(0.15, 0.85)(g);
    if (!add_parameters(m, a0, g)) continue;
    ++used;
    INFO("seed " << 2000 + seed << ", " << m.robots << " robots");
    const double wa = std::uniform_real_distribution<double>(0.01, 0.15)(g), wd = std::uniform_real_distribution<double>(0.0, 0.05)(g);
    ParameterBox box{{a0 - wa, -wd}, {a0 + wa, wd}, {}};
    AnalysisOptions o;
    const BoxProblem problem = named_box_problem(m, {0, 1}, o);
    BoxBoundsOptions bo;
    bo.gap = 1e-3;
    bo.max_boxes = 400;
    bo.max_rounds_boxes = 100;
    bo.rounds_gap = 1e-3;
    const BoxBoundsResult r = bound_over_box(problem, box, bo);
    CHECK(r.success.low <= r.success.high);
    CHECK(r.success.low <= r.worst.p_success + 1e-12);  // a point's value is a double analysis (rounding)
    CHECK(r.best.p_success <= r.success.high + 1e-12);
    if (r.reached) {
      CHECK(r.worst.p_success - r.success.low <= bo.gap);
      ++proper;
    }
    check_rounds_search(r, bo.gap, refined);
    for (int k = 0; k < 20; ++k) {
      const std::vector<double> point = {std::uniform_real_distribution<double>(box.low[0], box.high[0])(g),
                                         std::uniform_real_distribution<double>(box.low[1], box.high[1])(g)};
      const BoxValue v = problem.exact(point);
      CHECK(r.success.low <= v.p_success + 1e-12);
      CHECK(v.p_success <= r.success.high + 1e-12);
      CHECK(r.failure.low <= v.p_failure + 1e-12);
      CHECK(v.p_failure <= r.failure.high + 1e-12);
      check_rounds(r, v.expected_rounds);
    }
  }
  CHECK(used > n / 2);
  CHECK(proper > test::scaled_threshold(15, 40));
  CHECK(refined > test::scaled_threshold(10, 40));
}
