// The outcomes other than a plain answer: NotConverged, Singular, InvalidInput, ResidualTooLarge; the
// exit-mass diagonal near 1 − Q_ii ≈ 0; the empty system; the solver names.
#include "RandomSystems.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace mrsc::solver;

namespace {
std::unique_ptr<LinearSolver> solver_of(SolverKind kind, SolverOptions options = {}) {
  options.kind = kind;
  return make_solver(options);
}

const auto kAllKinds = {SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative, SolverKind::Rational};
}  // namespace

TEST_CASE("The iterative solver with a tiny iteration limit reports NotConverged with its error") {
  const auto system = testing::random_system(400, 400, 21);  // one strongly connected component
  SolverOptions options;
  options.max_iterations = 1;
  Columns<double> X;
  const SolveResult result =
      solver_of(SolverKind::Iterative, options)->solve(system.Q, system.exit, testing::test_columns(400, 21), X);
  INFO(result.detail);
  REQUIRE(result.status == SolveStatus::NotConverged);
  REQUIRE(result.iterations == 1);
  CHECK_THAT(result.detail, Catch::Contains("relative residual") && Catch::Contains("not reached"));
  REQUIRE(X.size() == 3);  // the rejected attempt is kept for inspection
}

TEST_CASE("A closed class passed in by mistake is Singular for every backend") {
  const SolverKind kind = GENERATE(values(kAllKinds));
  const bool transposed = GENERATE(false, true);
  INFO(to_string(kind) << (transposed ? ", transposed" : ""));
  // 0 → {1 ↔ 2} closed (exit 0); 3 waits surely (Q_33 = 1); 4 is fine.
  const CsrMatrix<double> Q{5, {0, 2, 3, 4, 5, 6}, {1, 4, 2, 1, 3, 4}, {0.5, 0.25, 1.0, 1.0, 1.0, 0.5}};
  const std::vector<double> exit{0.25, 0.0, 0.0, 0.0, 0.5};
  Columns<double> X{{1}};
  const auto solver = solver_of(kind);
  const SolveResult result = transposed ? solver->solve_transposed(Q, exit, {{1, 1, 1, 1, 1}}, X)
                                        : solver->solve(Q, exit, {{1, 1, 1, 1, 1}}, X);
  REQUIRE(result.status == SolveStatus::Singular);
  CHECK_THAT(result.detail, Catch::Contains("closed class"));
  REQUIRE(X.empty());
}

TEST_CASE("Malformed input is InvalidInput with a message, for every backend") {
  const SolverKind kind = GENERATE(values(kAllKinds));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    CsrMatrix<double> Q;
    std::vector<double> exit;
    Columns<double> B;
    const char* message;
  };
  const CsrMatrix<double> good{2, {0, 1, 2}, {1, 0}, {0.5, 0.5}};
  const Case bad = GENERATE_COPY(values<Case>({
      {"short row_begin", {2, {0, 1}, {1}, {0.5}}, {0.5, 0.5}, {{1, 1}}, "row_begin"},
      {"row_begin beyond the entries, then back", {3, {0, 3, 1, 2}, {1, 0}, {0.5, 0.5}}, {0.5, 0.5, 0.5}, {{1, 1, 1}},
       "row_begin"},
      {"column out of range", {2, {0, 1, 2}, {2, 0}, {0.5, 0.5}}, {0.5, 0.5}, {{1, 1}}, "outside [0, 2)"},
      {"negative probability", {2, {0, 1, 2}, {1, 0}, {-0.5, 0.5}}, {1.5, 0.5}, {{1, 1}}, "negative"},
      {"NaN probability", {2, {0, 1, 2}, {1, 0}, {nan, 0.5}}, {0.5, 0.5}, {{1, 1}}, "not finite"},
      {"wrong exit length", good, {0.5}, {{1, 1}}, "exit has 1"},
      {"exit inconsistent with Q", good, {0.5, 0.25}, {{1, 1}}, "not 1"},
      {"short right-hand side", good, {0.5, 0.5}, {{1}}, "right-hand side 0"},
      {"infinite right-hand side", good, {0.5, 0.5}, {{1, std::numeric_limits<double>::infinity()}}, "not finite"},
  }));
  INFO(to_string(kind) << ": " << bad.name);
  Columns<double> X;
  const SolveResult result = solver_of(kind)->solve(bad.Q, bad.exit, bad.B, X);
  REQUIRE(result.status == SolveStatus::InvalidInput);
  CHECK_THAT(result.detail, Catch::Contains(bad.message));
}

TEST_CASE("The exit-mass diagonal is exact where 1 - Q_ii cancels") {
  // State 0 leaves with probability 1e-13 per step (the rest is a self-loop), state 1 moves to 0 or
  // exits. Expected steps: x_0 = 1 / exit_0, x_1 = 1 + x_0 / 2 (probabilities 1/2).
  const double tiny = 1e-13;
  const CsrMatrix<double> Q{2, {0, 1, 2}, {0, 0}, {1.0 - tiny, 0.5}};
  const std::vector<double> exit{tiny, 0.5};
  const double exact_x0 = mpq_class(1 / mpq_class(tiny)).get_d();
  const double naive_x0 = 1.0 / (1.0 - Q.val[0]);
  REQUIRE(std::fabs(naive_x0 - exact_x0) / exact_x0 > 1e-6);  // the naive diagonal loses digits

  const SolverKind kind = GENERATE(values(kAllKinds));
  INFO(to_string(kind));
  Columns<double> X;
  const SolveResult result = solver_of(kind)->solve(Q, exit, {{1, 1}}, X);
  INFO(result.detail);
  REQUIRE(result.ok());
  REQUIRE(result.residual <= 1e-9);
  REQUIRE(std::fabs(X[0][0] - exact_x0) / exact_x0 <= 1e-14);
  REQUIRE(std::fabs(X[0][1] - (1 + exact_x0 / 2)) / exact_x0 <= 1e-14);
}

TEST_CASE("The exit-mass diagonal is exact inside a larger component too") {
  // 0 ↔ 1 with 0 almost never leaving: the component goes to the block LU (UMFPACK, SLIP_LU).
  const double tiny = 1e-13;
  const CsrMatrix<double> Q{2, {0, 2, 3}, {0, 1, 0}, {1.0 - 2 * tiny, tiny, 0.5}};
  const std::vector<double> exit{tiny, 0.5};
  // Exactly: A = [[2t, −t], [−1/2, 1]] (t = exit_0 = Q_01), so x_0 = (1 + t) / (2t − t/2).
  Columns<double> reference;
  REQUIRE(solver_of(SolverKind::Rational)->solve(Q, exit, {{1, 1}}, reference).exact);
  const mpq_class t(tiny);
  const double x0 = mpq_class((1 + t) / (2 * t - t / 2)).get_d();
  REQUIRE(std::fabs(reference[0][0] - x0) <= 1e-15 * x0);

  const SolverKind kind = GENERATE(SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative);
  INFO(to_string(kind));
  Columns<double> X;
  const SolveResult result = solver_of(kind)->solve(Q, exit, {{1, 1}}, X);
  INFO(result.detail);
  REQUIRE(result.ok());
  REQUIRE(testing::relative_difference(X, reference) <= 1e-12 * reference[0][0]);
}

TEST_CASE("A residual above the limit is ResidualTooLarge, never a silent answer") {
  const auto system = testing::random_system(100, 25, 8);
  SolverOptions options;
  options.residual_limit = 1e-300;
  const SolverKind kind = GENERATE(SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative);
  Columns<double> X;
  const SolveResult result = solver_of(kind, options)->solve(system.Q, system.exit, testing::test_columns(100, 8), X);
  REQUIRE(result.status == SolveStatus::ResidualTooLarge);
  REQUIRE(result.residual > 1e-300);
  CHECK_THAT(result.detail, Catch::Contains("exceeds the limit"));
}

TEST_CASE("The empty system is solved by every backend") {
  const SolverKind kind = GENERATE(values(kAllKinds));
  Columns<double> X;
  const SolveResult result = solver_of(kind)->solve(CsrMatrix<double>{}, {}, {{}}, X);
  INFO(result.detail);
  REQUIRE(result.ok());
  REQUIRE(X == Columns<double>{{}});
}

TEST_CASE("Solver names parse and print both ways") {
  for (SolverKind kind : kAllKinds) REQUIRE(parse_solver_kind(to_string(kind)) == kind);
  REQUIRE(solver_kind_names() == "topological, lu, iterative, rational");
  REQUIRE_FALSE(try_parse_solver_kind("gauss").has_value());
  REQUIRE_THROWS_AS(parse_solver_kind("gauss"), mrsc::InputError);
  REQUIRE(to_string(SolveStatus::ResidualTooLarge) == "residual too large");
}

TEST_CASE("A view whose offsets rise past its entries and fall back is refused before a row is read") {
  // row 0 would claim entries 0..2 of two: the offsets are checked against the entries first.
  const std::vector<std::int64_t> row_begin{0, 3, 1, 2};
  const std::vector<int> col{1, 0};
  const std::vector<double> val{0.5, 0.5};
  const CsrView<double> Q(3, row_begin.data(), col.data(), val.data());
  const auto problem = find_input_problem(Q, {0.5, 0.5, 0.5}, {{1, 1, 1}}, 1e-9);
  REQUIRE(problem.has_value());
  CHECK_THAT(*problem, Catch::Contains("row_begin decreases at row 1"));
}
