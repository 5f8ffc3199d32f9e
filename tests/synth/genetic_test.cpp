// Method 4 with the genetic algorithm (Fig. 4.7): the generation plan, reproducibility for a seed, and
// a result at least as good as the deterministic baseline (which seeds the population).
#include <catch2/catch.hpp>

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "synth/Fixtures.hpp"
#include "mrsc/synth/PActGenetic.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"

using namespace mrsc;
using namespace mrsc::synth;

namespace {

SynthOptions ga(std::uint64_t seed = 1) {
  SynthOptions o;
  o.method = Method::PActNoISNoComm;
  o.seed = seed;
  return o;
}

std::vector<std::string> texts(const Model& m) {
  std::vector<std::string> out;
  for (const auto& r : m.controller->act) out.push_back(rule_text(m, r));
  return out;
}

double p_success(const Model& m) { return analyze(m, {}).p_success.value; }

}  // namespace

TEST_CASE("a generation keeps the elite and adds mutants and crossovers in the given percentages", "[synth][ga]") {
  const GenerationPlan p = generation_plan(GeneticOptions{});
  CHECK(p.elite == 4);
  CHECK(p.mutation == 8);
  CHECK(p.crossover == 8);
  CHECK(p.immigrants == 0);
  GeneticOptions small;
  small.population = 10;
  small.elite = 1;  // rounds to 0, but one chromosome is always kept
  small.mutation = 30;
  small.crossover = 30;
  const GenerationPlan q = generation_plan(small);
  CHECK(q.elite == 1);
  CHECK(q.immigrants == 3);
  GeneticOptions over;
  over.mutation = 60;
  over.crossover = 60;
  CHECK_THROWS_AS(generation_plan(over), InputError);
}

TEST_CASE("the genetic algorithm is reproducible for a seed", "[synth][ga]") {
  const Model m = test::aliasing_world(2);
  const SynthesisResult a = synthesize(m, ga(7)), b = synthesize(m, ga(7)), c = synthesize(m, ga(8));
  CHECK(texts(a.model) == texts(b.model));
  REQUIRE(a.decisions.size() == b.decisions.size());
  for (std::size_t i = 0; i < a.decisions.size(); ++i) CHECK(a.decisions[i].text == b.decisions[i].text);
  CHECK(a.evaluations == b.evaluations);
  // Another seed explores differently (the controllers may still coincide; the search does not).
  bool differs = texts(a.model) != texts(c.model);
  for (std::size_t i = 0; i < a.decisions.size() && i < c.decisions.size(); ++i) differs = differs || a.decisions[i].text != c.decisions[i].text;
  CHECK(differs);
}

TEST_CASE("the genetic algorithm beats the deterministic baseline on the aliasing example", "[synth][ga][aliasing]") {
  const Model m = test::aliasing_world(2);
  const SynthesisResult r = synthesize(m, ga());
  const double baseline = p_success(synthesize(m, SynthOptions{}).model);
  CHECK(baseline == Approx(0.25).margin(1e-12));
  CHECK(p_success(r.model) > baseline + 0.3);
  CHECK(classify(*r.model.controller).str() == "PAct-NoIS-NoComm");
  CHECK_FALSE(has_error(check_controller(r.model).findings));
  // Fitness is cached per chromosome: fewer evaluations than population x (generations + 1).
  CHECK(r.evaluations < 20 * 31);
}

TEST_CASE("the genetic algorithm runs with the Monte Carlo evaluator, reproducibly", "[synth][ga][mc]") {
  const Model m = test::aliasing_world(2);
  SynthOptions o = ga(3);
  o.evaluator.kind = EvaluatorKind::MonteCarlo;
  o.evaluator.trials = 2000;
  o.evaluator.threads = 1;
  o.genetic.population = 8;
  o.genetic.generations = 3;
  const SynthesisResult a = synthesize(m, o), b = synthesize(m, o);
  CHECK(texts(a.model) == texts(b.model));
  CHECK(a.evaluator.find("Monte Carlo") != std::string::npos);
  REQUIRE(a.evaluation);
  CHECK(a.evaluation->p_success >= 0.25 - 0.05);
}

TEST_CASE("the genetic algorithm beats the baseline on Construction Task 1", "[synth][ga][construction]") {
  const Model world = test::example("examples/construction/task1-world.yaml");
  const SynthesisResult r = synthesize(world, ga());
  CHECK(p_success(r.model) > 10 * p_success(synthesize(world, SynthOptions{}).model));
  CHECK_FALSE(has_error(check_controller(r.model).findings));
}
