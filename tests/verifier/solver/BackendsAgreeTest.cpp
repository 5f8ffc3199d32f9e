// The four backends against each other and against a dense LU, on random systems with tiny and with
// large components, for A x = b and for the transposed system.
#include "RandomSystems.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <catch2/catch.hpp>

using namespace mrsc::solver;
using mrsc::solver::testing::TestSystem;

namespace {
struct Solved {
  SolveResult result;
  Columns<double> X;
};

Solved solve_with(SolverKind kind, const TestSystem& system, const Columns<double>& B, bool transposed) {
  SolverOptions options;
  options.kind = kind;
  const auto solver = make_solver(options);
  REQUIRE(solver->name() == to_string(kind));
  Solved solved;
  solved.result = transposed ? solver->solve_transposed(system.Q, system.exit, B, solved.X)
                             : solver->solve(system.Q, system.exit, B, solved.X);
  return solved;
}

// Solves with every backend and checks each against the dense reference and the topological answer.
void check_backends_agree(const TestSystem& system, std::uint64_t seed, bool transposed) {
  const Columns<double> B = testing::test_columns(system.Q.n, seed);
  const Columns<double> dense = testing::dense_reference(system, B, transposed);
  const Solved reference = solve_with(SolverKind::Topological, system, B, transposed);
  REQUIRE(reference.result.ok());

  for (SolverKind kind : {SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative, SolverKind::Rational}) {
    INFO("backend " << to_string(kind) << (transposed ? ", transposed" : "") << ": " << reference.result.detail);
    const Solved solved = solve_with(kind, system, B, transposed);
    INFO(solved.result.detail);
    REQUIRE(solved.result.status == SolveStatus::Converged);
    REQUIRE(solved.result.residual <= SolverOptions{}.residual_limit);
    REQUIRE(solved.result.residual == residual_inf(system.Q, system.exit, solved.X, B, transposed));
    REQUIRE(testing::relative_difference(solved.X, dense) <= 1e-10);
    REQUIRE(testing::relative_difference(solved.X, reference.X) <= 1e-10);
    if (kind == SolverKind::Rational) {
      REQUIRE(solved.result.exact);
      REQUIRE(testing::relative_difference(reference.X, solved.X) <= 1e-12);
    }
  }
}
}  // namespace

TEST_CASE("All four backends agree on task chains whose components are single states") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(1, 2, 3, 4));
  const bool transposed = GENERATE(false, true);
  check_backends_agree(testing::random_system(150, 1, seed), seed, transposed);
}

TEST_CASE("All four backends agree on systems of large strongly connected components") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(11, 12, 13));
  const int block = GENERATE(8, 30);
  const bool transposed = GENERATE(false, true);
  check_backends_agree(testing::random_system(120, block, seed), seed, transposed);
}

TEST_CASE("All four backends agree when one component holds every state") {
  const bool transposed = GENERATE(false, true);
  check_backends_agree(testing::random_system(60, 60, 99), 99, transposed);
}

TEST_CASE("The topological solver reports its components and a residual within the limit") {
  const TestSystem system = testing::random_system(200, 10, 5);
  const Columns<double> B = testing::test_columns(200, 5);
  const Solved solved = solve_with(SolverKind::Topological, system, B, false);
  REQUIRE(solved.result.ok());
  CHECK_THAT(solved.result.detail, Catch::Contains("20 components") && Catch::Contains("20 by dense LU"));
  REQUIRE(solved.result.residual > 0.0);  // a real measurement: doubles leave some rounding
  REQUIRE(solved.result.residual <= 1e-12);
  REQUIRE(solved.X.size() == 3);
}
