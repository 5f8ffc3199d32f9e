// The exact gradient of P(success), E[rounds] and P(success within K) with respect to rule
// probabilities agrees with central finite differences of the exact analysis.
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Gradient.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mrsc;

namespace {

// Rule probabilities strictly inside (0, 1), so that finite differences stay in the domain.
std::vector<RuleRef> interior_rules(const Model& m) {
  std::vector<RuleRef> out;
  const Controller& c = *m.controller;
  for (std::size_t i = 0; i < c.act.size(); ++i)
    if (c.act[i].p.value() > 0.05 && c.act[i].p.value() < 0.95) out.push_back({RuleRef::Kind::Act, static_cast<int>(i)});
  for (std::size_t i = 0; i < c.istate.size(); ++i)
    if (c.istate[i].p.value() > 0.05 && c.istate[i].p.value() < 0.95) out.push_back({RuleRef::Kind::IState, static_cast<int>(i)});
  for (std::size_t i = 0; i < c.comm.size(); ++i)
    if (c.comm[i].p.value() > 0.05 && c.comm[i].p.value() < 0.95) out.push_back({RuleRef::Kind::Comm, static_cast<int>(i)});
  return out;
}

Probability& rule_p(Model& m, const RuleRef& r) {
  Controller& c = *m.controller;
  if (r.kind == RuleRef::Kind::Act) return c.act[static_cast<std::size_t>(r.index)].p;
  if (r.kind == RuleRef::Kind::IState) return c.istate[static_cast<std::size_t>(r.index)].p;
  return c.comm[static_cast<std::size_t>(r.index)].p;
}

}  // namespace

TEST_CASE("the exact gradient matches central finite differences on random models", "[gradient]") {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Model m = test::random_model(seed);
    auto params = interior_rules(m);
    if (params.empty()) continue;
    INFO("seed " << seed);
    GradientOptions go;
    go.horizon = 5;
    GradientResult g = success_gradient(m, params, go);
    AnalysisOptions ao;
    ao.horizon = 5;
    AnalysisResult base = analyze(m, ao);
    CHECK(g.p_success == Approx(base.p_success.value).margin(1e-12));
    CHECK(g.p_within.value() == Approx(base.horizon->p_success.value).margin(1e-12));
    for (std::size_t k = 0; k < params.size(); ++k) {
      const double h = 1e-6;
      Model up = m, down = m;
      double x = rule_p(m, params[k]).value();
      rule_p(up, params[k]) = Probability(mpq_class(x + h));
      rule_p(down, params[k]) = Probability(mpq_class(x - h));
      AnalysisResult a = analyze(up, ao), b = analyze(down, ao);
      CHECK(g.d_success[k] == Approx((a.p_success.value - b.p_success.value) / (2 * h)).margin(1e-6));
      CHECK(g.d_within[k] == Approx((a.horizon->p_success.value - b.horizon->p_success.value) / (2 * h)).margin(1e-6));
      if (g.expected_rounds && a.expected_rounds && b.expected_rounds)
        CHECK(g.d_expected_rounds[k] == Approx((a.expected_rounds->value - b.expected_rounds->value) / (2 * h)).epsilon(1e-5).margin(1e-5));
      ++checked;
    }
  }
  CHECK(checked > 20);
}

TEST_CASE("the gradient at a deterministic rule sees the direction in which it could change", "[gradient]") {
  // Stateless aliasing with one robot: P = p_a / (p_a + p_b) where p_a, p_b are the two rules'
  // probabilities (each round S0 sees <y> or <x> with 1/2; the first firing decides). At p = 1:
  // dP/dp_a = p_b / (p_a + p_b)^2 = 1/4 and dP/dp_b = -1/4.
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.robots = 1;
  GradientResult g = success_gradient(m, {{RuleRef::Kind::Act, 0}, {RuleRef::Kind::Act, 1}}, {});
  CHECK(g.p_success == Approx(0.5));
  CHECK(g.d_success[0] == Approx(0.25));
  CHECK(g.d_success[1] == Approx(-0.25));
}
