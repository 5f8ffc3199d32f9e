// The exact engine against the brute force on random population worlds (N <= 3): robots one by one,
// every view and every order enumerated, against the counting abstraction over (role, internal state).
#include "mrsc/parse/ModelReader.hpp"
#include "support/BruteForce.hpp"
#include "support/RandomPopulation.hpp"
#include "support/TestScale.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {
constexpr int kSeeds = test::random_cases(200);
constexpr int kHorizon = 5;
}  // namespace

TEST_CASE("the rational analysis equals the brute force exactly on 200 random population worlds", "[analysis][brute][population]") {
  int succeeding = 0, failing = 0, stuck = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const std::string text = test::random_population_yaml(seed);
    INFO("seed " << seed << "\n" << text);
    Model m = read_model_string(text, "random").model;
    test::BruteForceOptions bo;
    bo.horizon = kHorizon;
    test::BruteForceResult b = test::brute_force(m, bo);
    AnalysisOptions o;
    o.solver.kind = solver::SolverKind::Rational;
    AnalysisResult r = analyze(m, o);
    CHECK(*r.p_success.exact == b.success);
    CHECK(*r.p_failure.exact == b.failure);
    CHECK(*r.p_stuck.exact == b.stuck);
    for (const auto& [t, p] : r.terminal) CHECK(*p.exact == b.terminal[static_cast<std::size_t>(t)]);
    for (StateId s = 0; s < m.state_count(); ++s) CHECK(*r.reach[static_cast<std::size_t>(s)].exact == b.reach[static_cast<std::size_t>(s)]);
    REQUIRE(r.expected_rounds.has_value() == b.expected_rounds.has_value());
    if (b.expected_rounds) CHECK(*r.expected_rounds->exact == *b.expected_rounds);
    succeeding += sgn(b.success) > 0;
    failing += sgn(b.failure) > 0;
    stuck += sgn(b.stuck) > 0;

    AnalysisOptions d;
    d.horizon = kHorizon;
    AnalysisResult x = analyze(m, d);
    CHECK(x.p_success.value == Approx(b.success.get_d()).margin(1e-12));
    CHECK(x.horizon->p_success.value == Approx(b.success_within[kHorizon].get_d()).margin(1e-12));
    CHECK(x.horizon->p_failure.value == Approx(b.failure_within[kHorizon].get_d()).margin(1e-12));
  }
  // The generator reaches every kind of ending, so the comparison is not vacuous.
  INFO(succeeding << " succeed, " << failing << " fail, " << stuck << " get stuck");
  CHECK(succeeding >= test::scaled_threshold(20, 200));
  CHECK(failing >= test::scaled_threshold(15, 200));
  CHECK(stuck >= test::scaled_threshold(20, 200));
}
