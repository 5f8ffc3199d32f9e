// Grid search over the two rule probabilities of a small model, and the optimizer-against-grid checks
// shared by the fast (coarse grid) and the slow (fine grid) gradient tests.
#include "synth/Grid.hpp"

#include <catch2/catch.hpp>

#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/PActGradient.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

namespace mrsc::test {

using namespace mrsc::synth;

GridBest grid_search(const Model& world, const Objective& obj, int steps, double lower) {
  const auto rules = baseline_rules(world, {}, nullptr);
  REQUIRE(rules.size() == 2);
  GridBest best;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const double a = lower + (1 - lower) * i / steps, b = lower + (1 - lower) * j / steps;
      const GradientPoint p = gradient_point(world, rules, {a, b}, obj, 1'000'000);
      const double f = p.constraint > 0 ? -p.constraint : p.objective;
      if (f > best.fitness) best = {f, a, b};
    }
  return best;
}

double objective_fitness(const Model& m, const Objective& obj) {
  AnalysisOptions a;
  if (obj.kind == Objective::Kind::Within) a.horizon = obj.horizon;
  const AnalysisResult r = analyze(m, a);
  const double value = obj.kind == Objective::Kind::Within ? r.horizon->p_success.value : r.p_success.value;
  if (obj.max_expected_rounds && (!r.expected_rounds || r.expected_rounds->value > *obj.max_expected_rounds)) return -1;
  return value;
}

void check_against_grid(const Model& world, int steps) {
  Objective success;
  Objective within;
  within.kind = Objective::Kind::Within;
  within.horizon = 8;
  Objective constrained;
  constrained.max_expected_rounds = 6;
  for (const Objective& obj : {success, within, constrained}) {
    INFO(obj.describe());
    SynthOptions o;
    o.method = Method::PActNoISNoComm;
    o.optimizer = Optimizer::Gradient;
    o.objective = obj;
    const SynthesisResult r = synthesize(world, o);
    const GridBest g = grid_search(world, obj, steps, 1e-4);
    const double got = objective_fitness(r.model, obj);
    // At least the grid's best (up to the 4-decimal rounding of the written controller), and not far
    // above it: the grid is fine enough that its best is close to the optimum.
    CHECK(got >= g.fitness - 1e-4);
    CHECK(got <= g.fitness + 0.02);
  }
}

}  // namespace mrsc::test
