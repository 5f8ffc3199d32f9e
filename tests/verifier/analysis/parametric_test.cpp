// analyze --parametric (verifier/analysis/Parametric.hpp): the rational function of P(success),
// evaluated exactly, equals the rational solver's P(success) on random models.
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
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
