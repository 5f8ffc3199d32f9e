// The exact engine against the independent brute force of tests/support (robots one by one, every
// order of the acting robots, no counting abstraction) on random models that exercise every feature.
#include "support/BruteForce.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {
constexpr int kSeeds = 60;
constexpr int kHorizon = 6;
}  // namespace

TEST_CASE("the rational analysis equals the brute force exactly on 60 random models", "[analysis][brute]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed << ", " << m.robots << " robots");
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
    REQUIRE(r.expected_rounds_success.has_value() == b.expected_rounds_given_success.has_value());
    if (b.expected_rounds_given_success) CHECK(*r.expected_rounds_success->exact == *b.expected_rounds_given_success);
  }
}

TEST_CASE("every double solver agrees with the brute force to 1e-12 (iterative 1e-10) on 60 random models", "[analysis][brute]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    test::BruteForceOptions bo;
    bo.horizon = kHorizon;
    test::BruteForceResult b = test::brute_force(m, bo);
    for (auto k : {solver::SolverKind::Topological, solver::SolverKind::Lu, solver::SolverKind::Iterative}) {
      INFO("seed " << seed << ", solver " << solver::to_string(k));
      AnalysisOptions o;
      o.solver.kind = k;
      o.horizon = kHorizon;
      AnalysisResult r = analyze(m, o);
      double tol = k == solver::SolverKind::Iterative ? 1e-10 : 1e-12;
      CHECK(r.p_success.value == Approx(b.success.get_d()).margin(tol));
      CHECK(r.p_failure.value == Approx(b.failure.get_d()).margin(tol));
      CHECK(r.p_stuck.value == Approx(b.stuck.get_d()).margin(tol));
      for (StateId s = 0; s < m.state_count(); ++s)
        CHECK(r.reach[static_cast<std::size_t>(s)].value == Approx(b.reach[static_cast<std::size_t>(s)].get_d()).margin(tol));
      CHECK(r.horizon->p_success.value == Approx(b.success_within[kHorizon].get_d()).margin(1e-12));
      CHECK(r.horizon->p_failure.value == Approx(b.failure_within[kHorizon].get_d()).margin(1e-12));
    }
  }
}
