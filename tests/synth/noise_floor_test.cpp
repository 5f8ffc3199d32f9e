// `--noise-floor auto`, the default of methods 2 and 3 (issue 12, "Synthesis defaults that give good
// controllers"): the floor is chosen among the candidates by the evaluator, reported, and the result
// is at least as good, by the exact analysis done here independently, as the method with every other
// candidate floor; and with default options the methods keep the dissertation's order on Task 1.
#include <catch2/catch.hpp>

#include "synth/Fixtures.hpp"
#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace mrsc;
using namespace mrsc::synth;

namespace {

double p_success(const Model& m) { return analyze(m, {}).p_success.value; }

Model task1(int robots) {
  Model m = test::example("examples/construction/task1-world.yaml");
  m.robots = robots;
  return m;
}

SynthOptions defaults(Method m) {
  SynthOptions o;
  o.method = m;
  return o;
}

// The default chose a floor, says so, and beat (or tied) every candidate, each synthesized again
// with that floor given and scored by the exact analysis.
void check_auto_is_best(const Model& world, Method method) {
  const SynthesisResult r = synthesize(world, defaults(method));
  REQUIRE(r.noise_floor);
  CHECK(r.noise_floor->automatic);
  const std::vector<double> floors = noise_floor_candidates(world);
  REQUIRE(r.noise_floor->tried.size() == floors.size());
  REQUIRE(floors.front() == 0.0);
  int chosen = 0;
  for (std::size_t i = 0; i < floors.size(); ++i) {
    CHECK(r.noise_floor->tried[i].floor == floors[i]);
    chosen += r.noise_floor->tried[i].chosen ? 1 : 0;
    if (r.noise_floor->tried[i].chosen) CHECK(r.noise_floor->chosen == floors[i]);
  }
  CHECK(chosen == 1);
  // Reported in the decisions too (text, -o header and --json all print them).
  REQUIRE_FALSE(r.decisions.empty());
  CHECK(r.decisions.back().kind == "noise-floor");
  CHECK(r.decisions.back().candidates.size() == floors.size());

  const double got = p_success(r.model);
  double at_zero = 0.0;
  for (std::size_t i = 0; i < floors.size(); ++i) {
    SynthOptions o = defaults(method);
    o.noise_floor = floors[i];
    const SynthesisResult fixed = synthesize(world, o);
    const double p = p_success(fixed.model);
    INFO("floor " << floors[i] << ": P(success) " << p << ", auto chose " << r.noise_floor->chosen << " with " << got);
    CHECK(got >= p * (1 - 1e-9));
    CHECK(r.noise_floor->tried[i].p_success == Approx(p).epsilon(1e-9));
    if (i == 0) at_zero = p;
  }
  // On Task 1 the literal floor 0 is not the best: the default must not fall back to it.
  CHECK(r.noise_floor->chosen > 0.0);
  CHECK(got > 2 * at_zero);
}

}  // namespace

TEST_CASE("the noise floor candidates are 0 and every distinct O(s, x) below 1", "[synth][noise-floor]") {
  const Model m = task1(3);
  const std::vector<double> floors = noise_floor_candidates(m);
  CHECK(floors.front() == 0.0);
  CHECK(std::is_sorted(floors.begin(), floors.end()));
  CHECK(std::adjacent_find(floors.begin(), floors.end()) == floors.end());
  CHECK(floors.back() < 1.0);
  // The misreadings (at most 0.0575) and the true sites (at least 0.098) are both among them.
  // (as doubles: the model's O values are products of the construction noise, 0.0575 is 0.057499999...)
  auto has = [&](double x) { return std::any_of(floors.begin(), floors.end(), [&](double f) { return std::fabs(f - x) < 1e-12; }); };
  CHECK(has(0.0575));
  CHECK(has(0.4425));
}

TEST_CASE("a given noise floor is used as it is and reported as given", "[synth][noise-floor]") {
  SynthOptions o = defaults(Method::DActNoISComm);
  o.noise_floor = 0.06;
  const SynthesisResult r = synthesize(task1(3), o);
  REQUIRE(r.noise_floor);
  CHECK_FALSE(r.noise_floor->automatic);
  CHECK(r.noise_floor->chosen == 0.06);
  CHECK(r.noise_floor->tried.empty());
  // Methods 1 and 4 have no floor.
  CHECK_FALSE(synthesize(task1(3), defaults(Method::DActNoISNoComm)).noise_floor);
  o.noise_floor = 1.0;
  CHECK_THROWS(synthesize(task1(3), o));
}

TEST_CASE("by default method 3 chooses its noise floor: the best candidate by the exact analysis", "[synth][noise-floor][comm]") {
  check_auto_is_best(task1(3), Method::DActNoISComm);
}

TEST_CASE("by default method 2 chooses its noise floor: the best candidate by the exact analysis", "[synth][noise-floor][is]") {
  check_auto_is_best(task1(3), Method::DActISNoComm);
}

TEST_CASE("with default options Task 1 keeps the dissertation's order: IS and Comm above PAct above NoIS", "[synth][noise-floor][order]") {
  const Model world = task1(3);
  const double nois = p_success(synthesize(world, defaults(Method::DActNoISNoComm)).model);
  const double is = p_success(synthesize(world, defaults(Method::DActISNoComm)).model);
  const double comm = p_success(synthesize(world, defaults(Method::DActNoISComm)).model);
  const double pact = p_success(synthesize(world, defaults(Method::PActNoISNoComm)).model);
  INFO("3 robots: NoIS " << nois << ", IS " << is << ", Comm " << comm << ", PAct " << pact);
  CHECK(is > pact);
  CHECK(comm > pact);
  CHECK(pact > nois);
}

TEST_CASE("the evaluator answers an identical model from its memo and evaluates a changed one anew", "[synth][evaluator]") {
  Model m = task1(3);
  SynthOptions o = defaults(Method::DActNoISComm);
  o.noise_floor = 0.06;
  Model with = synthesize(m, o).model;
  Evaluator e(EvaluatorOptions{});
  const Evaluation first = e.evaluate(with);
  const Evaluation again = e.evaluate(with);
  CHECK(e.evaluations() == 1);
  CHECK(e.repeats() == 1);
  CHECK(again.p_success == first.p_success);  // the same Evaluation, not a recomputation
  Model fewer = with;
  fewer.robots = 2;  // a different model: evaluated, and its value differs
  const Evaluation other = e.evaluate(fewer);
  CHECK(e.evaluations() == 2);
  CHECK(other.p_success != first.p_success);
  CHECK(other.p_success == analyze(fewer, {}).p_success.value);
}

TEST_CASE("a floor whose run hits --max-states is skipped and reported, and the best of the others is kept", "[synth][noise-floor]") {
  const Model m = task1(3);
  SynthOptions unlimited = defaults(Method::DActISNoComm);
  const SynthesisResult all = synthesize(m, unlimited);
  SynthOptions guarded = unlimited;
  guarded.evaluator.max_states = 40;  // the larger controllers of the low floors need more chain states
  const SynthesisResult r = synthesize(m, guarded);
  REQUIRE(r.noise_floor);
  REQUIRE(r.noise_floor->tried.size() == all.noise_floor->tried.size());
  int skipped = 0;
  double best = -1;
  for (std::size_t i = 0; i < r.noise_floor->tried.size(); ++i) {
    const auto& t = r.noise_floor->tried[i];
    INFO("floor " << t.floor);
    if (!t.skipped.empty()) {
      ++skipped;
      CHECK_THAT(t.skipped, Catch::Contains("--max-states 40"));
      CHECK_FALSE(t.chosen);
      continue;
    }
    // A floor that fitted gave what it gives without the guard.
    CHECK(t.p_success == all.noise_floor->tried[i].p_success);
    best = std::max(best, t.p_success);
  }
  CHECK(skipped > 0);
  CHECK(skipped < static_cast<int>(r.noise_floor->tried.size()));
  CHECK(r.evaluation->p_success == best);
}
