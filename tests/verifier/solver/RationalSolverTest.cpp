// The exact backend on hand-solvable systems (exact fractions), its exact residual check, and its
// confinement of SLIP_LU's global state (GMP allocators) across repeated use.
#include "RandomSystems.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <catch2/catch.hpp>

using namespace mrsc::solver;

namespace {
mpq_class q(const char* text) {
  mpq_class value(text);
  value.canonicalize();
  return value;
}

CsrMatrix<mpq_class> dense_rows(const std::vector<std::vector<mpq_class>>& rows) {
  CsrMatrix<mpq_class> Q{static_cast<int>(rows.size()), {0}, {}, {}};
  for (const auto& row : rows) {
    for (std::size_t j = 0; j < row.size(); ++j)
      if (sgn(row[j]) != 0) {
        Q.col.push_back(static_cast<int>(j));
        Q.val.push_back(row[j]);
      }
    Q.row_begin.push_back(Q.nonzeros());
  }
  return Q;
}

SolverOptions exact_row_sums() {
  SolverOptions options;
  options.row_sum_tolerance = 0;
  return options;
}
}  // namespace

TEST_CASE("The rational solver gives exact fractions for a 2-state cycle") {
  // Q = [[1/2, 1/4], [1/3, 1/3]]: det(I − Q) = 1/4, (I − Q)⁻¹ = [[8/3, 1], [4/3, 2]].
  const auto Q = dense_rows({{q("1/2"), q("1/4")}, {q("1/3"), q("1/3")}});
  const std::vector<mpq_class> exit{q("1/4"), q("1/3")};
  const RationalSolver solver(exact_row_sums());

  SECTION("expected steps to absorption") {
    Columns<mpq_class> X;
    const SolveResult result = solver.solve(Q, exit, {{1, 1}}, X);
    REQUIRE(result.status == SolveStatus::Converged);
    REQUIRE(result.exact);
    REQUIRE(result.residual == 0.0);
    REQUIRE(X == Columns<mpq_class>{{q("11/3"), q("10/3")}});
  }
  SECTION("expected visits from state 0, by the transposed system") {
    Columns<mpq_class> V;
    const SolveResult result = solver.solve_transposed(Q, exit, {{1, 0}}, V);
    REQUIRE(result.status == SolveStatus::Converged);
    REQUIRE(result.exact);
    REQUIRE(V == Columns<mpq_class>{{q("8/3"), q("1")}});  // visits sum to the expected steps 11/3
  }
}

TEST_CASE("The rational solver gives the gambler's ruin probabilities exactly") {
  // Fortune 1..3 of 4, up with 1/3, down with 2/3: P(win from i) = (2^i − 1) / 15.
  const auto Q = dense_rows({{0, q("1/3"), 0}, {q("2/3"), 0, q("1/3")}, {0, q("2/3"), 0}});
  const std::vector<mpq_class> exit{q("2/3"), 0, q("1/3")};
  const Columns<mpq_class> win{{0, 0, q("1/3")}};
  Columns<mpq_class> X;
  const SolveResult result = RationalSolver(exact_row_sums()).solve(Q, exit, win, X);
  REQUIRE(result.status == SolveStatus::Converged);
  REQUIRE(result.exact);
  CHECK_THAT(result.detail, Catch::Contains("SLIP_LU"));
  REQUIRE(X == Columns<mpq_class>{{q("1/15"), q("1/5"), q("7/15")}});
}

TEST_CASE("The rational solver solves single states with self-loops in closed form") {
  // 0 → 1 → exit; 0 waits with 1/2, 1 waits with 9/10.
  const auto Q = dense_rows({{q("1/2"), q("1/2")}, {0, q("9/10")}});
  const std::vector<mpq_class> exit{0, q("1/10")};
  Columns<mpq_class> X;
  const SolveResult result = RationalSolver(exact_row_sums()).solve(Q, exit, {{1, 1}}, X);
  REQUIRE(result.ok());
  REQUIRE(X == Columns<mpq_class>{{12, 10}});
  CHECK_THAT(result.detail, Catch::Contains("2 single states"));
}

TEST_CASE("The rational solver checks row sums exactly when the tolerance is 0") {
  const auto Q = dense_rows({{q("1/2")}});
  Columns<mpq_class> X;
  const RationalSolver exact(exact_row_sums());
  REQUIRE(exact.solve(Q, {q("1/2")}, {{1}}, X).ok());
  const SolveResult off = exact.solve(Q, {q("1/2") - q("1/100000000000000000000")}, {{1}}, X);
  REQUIRE(off.status == SolveStatus::InvalidInput);
  CHECK_THAT(off.detail, Catch::Contains("row 0") && Catch::Contains("not 1"));
  REQUIRE(X.empty());
}

TEST_CASE("A closed class is Singular for the rational solver") {
  const auto Q = dense_rows({{0, 1}, {1, 0}});
  Columns<mpq_class> X;
  const SolveResult result = RationalSolver().solve(Q, {0, 0}, {{1, 1}}, X);
  REQUIRE(result.status == SolveStatus::Singular);
  CHECK_THAT(result.detail, Catch::Contains("{0, 1}"));
}

TEST_CASE("Repeated rational solves leave GMP's allocators as they were") {
  void* (*allocate_before)(size_t);
  void* (*reallocate_before)(void*, size_t, size_t);
  void (*free_before)(void*, size_t);
  mp_get_memory_functions(&allocate_before, &reallocate_before, &free_before);

  const auto system = testing::random_system(40, 10, 3);
  const CsrMatrix<mpq_class> Q{system.Q.n, system.Q.row_begin, system.Q.col,
                               std::vector<mpq_class>(system.Q.val.begin(), system.Q.val.end())};
  const std::vector<mpq_class> exit(system.exit.begin(), system.exit.end());
  const Columns<mpq_class> B{std::vector<mpq_class>(40, 1)};
  Columns<mpq_class> first;
  REQUIRE(RationalSolver().solve(Q, exit, B, first).exact);
  for (int again = 0; again < 20; ++again) {
    Columns<mpq_class> X;
    REQUIRE(RationalSolver().solve(Q, exit, B, X).exact);
    REQUIRE(X == first);
  }

  void* (*allocate_after)(size_t);
  void* (*reallocate_after)(void*, size_t, size_t);
  void (*free_after)(void*, size_t);
  mp_get_memory_functions(&allocate_after, &reallocate_after, &free_after);
  REQUIRE(allocate_after == allocate_before);
  REQUIRE(reallocate_after == reallocate_before);
  REQUIRE(free_after == free_before);
  REQUIRE(residual_inf(Q, exit, first, B, false) == 0);
}
