// The topological solver's component sweep (closed form, dense LU up to kDenseLimit states, UMFPACK
// above) against a dense LU of the whole system and the lu backend, across the dense threshold.
#include "RandomSystems.hpp"
#include "mrsc/verifier/solver/DenseBlock.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <random>
#include <string>

using namespace mrsc::solver;
using mrsc::solver::testing::TestSystem;

namespace {
std::unique_ptr<LinearSolver> solver_of(SolverKind kind) {
  SolverOptions options;
  options.kind = kind;
  return make_solver(options);
}

SolveResult run(LinearSolver& solver, const TestSystem& s, const Columns<double>& B, Columns<double>& X,
                bool transposed) {
  return transposed ? solver.solve_transposed(s.Q, s.exit, B, X) : solver.solve(s.Q, s.exit, B, X);
}

// `columns` right-hand sides: the three of test_columns, then more random ones.
Columns<double> columns_of(int n, int columns, std::uint64_t seed) {
  Columns<double> B = testing::test_columns(n, seed);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  B.resize(static_cast<std::size_t>(columns), std::vector<double>(static_cast<std::size_t>(n)));
  for (std::size_t r = 3; r < B.size(); ++r)
    for (double& v : B[r]) v = value(rng);
  return B;
}

// Component sizes 1, 2, 63, 64, 65 and 100 (the threshold on both sides), singles in between, in an
// order drawn from the seed.
std::vector<int> sizes_across_the_threshold(std::uint64_t seed) {
  std::vector<int> sizes{1, 2, 63, 64, 65, 100, 1, 1, 3, 1, 20, 1};
  std::mt19937_64 rng(seed);
  std::shuffle(sizes.begin(), sizes.end(), rng);
  return sizes;
}

int count_of(const std::string& detail, const std::string& what) {  // "3 by dense LU" → 3
  const auto at = detail.find(what);
  if (at == std::string::npos) return 0;
  const auto start = detail.rfind(' ', at - 2);
  return std::stoi(detail.substr(start + 1, at - start - 1));
}
}  // namespace

TEST_CASE("The component sweep agrees with a dense LU of the whole system across the dense threshold") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(1, 2, 3));
  const bool transposed = GENERATE(false, true);
  const int columns = GENERATE(1, 3, 5);  // the sweep has code for 1 and 3 columns and for any number
  INFO("seed " << seed << (transposed ? ", transposed" : "") << ", " << columns << " columns");
  const TestSystem s = testing::random_blocks(sizes_across_the_threshold(seed), seed, seed * 31);
  const Columns<double> B = columns_of(s.Q.n, columns, seed);

  Columns<double> X, by_lu;
  const SolveResult result = run(*solver_of(SolverKind::Topological), s, B, X, transposed);
  INFO(result.detail);
  REQUIRE(result.status == SolveStatus::Converged);
  REQUIRE(result.residual <= 1e-12);
  REQUIRE(result.residual == residual_inf(s.Q, s.exit, X, B, transposed));
  // 12 components: the five singles in closed form, 2, 3, 20, 63 and 64 states dense, 65 and 100 sparse.
  CHECK(count_of(result.detail, "single states") == 5);
  CHECK(count_of(result.detail, "by dense LU") == 5);
  CHECK(count_of(result.detail, "by UMFPACK") == 2);
  CHECK_THAT(result.detail, Catch::Contains("the largest 100 states"));

  REQUIRE(testing::relative_difference(X, testing::dense_reference(s, B, transposed)) <= 1e-12);
  REQUIRE(run(*solver_of(SolverKind::Lu), s, B, by_lu, transposed).ok());
  REQUIRE(testing::relative_difference(X, by_lu) <= 1e-12);
}

TEST_CASE("The component sweep agrees with exact rationals on small components with self-loops") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(4, 5));
  const bool transposed = GENERATE(false, true);
  const TestSystem s = testing::random_blocks({1, 4, 1, 7, 2, 1, 5}, seed, seed);
  const Columns<double> B = testing::test_columns(s.Q.n, seed);
  Columns<double> X, exact;
  REQUIRE(run(*solver_of(SolverKind::Topological), s, B, X, transposed).ok());
  const SolveResult rational = run(*solver_of(SolverKind::Rational), s, B, exact, transposed);
  REQUIRE(rational.exact);
  REQUIRE(testing::relative_difference(X, exact) <= 1e-14);
}

TEST_CASE("Large components of one pattern reuse UMFPACK's symbolic analysis and still agree") {
  const bool transposed = GENERATE(false, true);
  const TestSystem s = testing::random_blocks({70, 70, 1, 70, 70}, 8, 8);  // one pattern, other values
  const Columns<double> B = testing::test_columns(s.Q.n, 8);
  Columns<double> X;
  const SolveResult result = run(*solver_of(SolverKind::Topological), s, B, X, transposed);
  INFO(result.detail);
  REQUIRE(result.ok());
  CHECK_THAT(result.detail, Catch::Contains("4 by UMFPACK (3 reusing its symbolic analysis)"));
  REQUIRE(testing::relative_difference(X, testing::dense_reference(s, B, transposed)) <= 1e-12);
}

TEST_CASE("One topological solver reused across systems of other sizes gives what fresh ones give") {
  const auto solver = solver_of(SolverKind::Topological);
  const std::vector<TestSystem> systems{testing::random_blocks(sizes_across_the_threshold(6), 6, 6),
                                        testing::random_system(50, 1, 7), testing::random_system(300, 10, 8),
                                        testing::random_blocks({65, 65}, 9, 9)};
  Columns<double> X;  // kept too: its old values must not leak into the next answer
  for (int round = 0; round < 2; ++round)
    for (const TestSystem& s : systems)
      for (const bool transposed : {false, true}) {
        const Columns<double> B = testing::test_columns(s.Q.n, 10);
        Columns<double> fresh;
        REQUIRE(run(*solver, s, B, X, transposed).ok());
        REQUIRE(run(*solver_of(SolverKind::Topological), s, B, fresh, transposed).ok());
        REQUIRE(X == fresh);
      }
}

TEST_CASE("Components given by the caller are used when they fit and refused when they do not") {
  const TestSystem s = testing::random_blocks(sizes_across_the_threshold(11), 11, 11);
  const Columns<double> B = testing::test_columns(s.Q.n, 11);
  const SccResult scc = transient_components(s.Q);
  const bool transposed = GENERATE(false, true);
  const SolverKind kind = GENERATE(SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative);
  INFO(to_string(kind) << (transposed ? ", transposed" : ""));
  const auto solver = solver_of(kind);
  Columns<double> found, given;
  REQUIRE(run(*solver, s, B, found, transposed).ok());
  const SolveResult with = transposed ? solver->solve_transposed(s.Q, s.exit, scc, B, given)
                                      : solver->solve(s.Q, s.exit, scc, B, given);
  REQUIRE(with.ok());
  REQUIRE(given == found);
  Columns<double> viewed;  // the same matrix as a view (how analyze passes the chain's own arrays)
  REQUIRE((transposed ? solver->solve_transposed(CsrView<double>(s.Q), s.exit, scc, B, viewed)
                      : solver->solve(CsrView<double>(s.Q), s.exit, scc, B, viewed))
              .ok());
  REQUIRE(viewed == found);

  SECTION("components in the wrong order") {
    SccResult reversed = scc;
    for (int c = 0; c < scc.count; ++c) {
      const int to = scc.count - 1 - c;
      reversed.begin[static_cast<std::size_t>(to) + 1] = 0;  // rebuilt below
      for (int i : scc.members(c)) reversed.component[static_cast<std::size_t>(i)] = to;
    }
    reversed.states.clear();
    reversed.begin.assign(1, 0);
    for (int c = scc.count - 1; c >= 0; --c) {
      for (int i : scc.members(c)) reversed.states.push_back(i);
      reversed.begin.push_back(static_cast<std::int64_t>(reversed.states.size()));
    }
    Columns<double> X{{1.0}};
    const SolveResult refused = transposed ? solver->solve_transposed(s.Q, s.exit, reversed, B, X)
                                           : solver->solve(s.Q, s.exit, reversed, B, X);
    REQUIRE(refused.status == SolveStatus::InvalidInput);
    CHECK_THAT(refused.detail, Catch::Contains("the components given are wrong"));
    REQUIRE(X.empty());
  }
}

TEST_CASE("The rational solver takes given components and gives the same exact answer") {
  const TestSystem s = testing::random_blocks({1, 3, 1, 2}, 12, 12);
  CsrMatrix<mpq_class> Q{s.Q.n, s.Q.row_begin, s.Q.col, std::vector<mpq_class>(s.Q.val.begin(), s.Q.val.end())};
  std::vector<mpq_class> exit(s.exit.begin(), s.exit.end());
  for (int i = 0; i < Q.n; ++i) {  // exact row sums: exit = 1 − Σ_j Q_ij in rationals
    mpq_class sum = 0;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) sum += Q.val[e];
    exit[i] = 1 - sum;
  }
  const Columns<mpq_class> B{std::vector<mpq_class>(static_cast<std::size_t>(Q.n), 1)};
  const RationalSolver solver;
  Columns<mpq_class> found, given;
  REQUIRE(solver.solve(Q, exit, B, found).exact);
  REQUIRE(solver.solve(Q, exit, transient_components(Q), B, given).exact);
  REQUIRE(given == found);
  SccResult merged = transient_components(Q);  // all states as one component: not strongly connected
  merged.count = 1;
  merged.begin = {0, Q.n};
  std::fill(merged.component.begin(), merged.component.end(), 0);
  std::sort(merged.states.begin(), merged.states.end());
  REQUIRE(solver.solve(Q, exit, merged, B, given).status == SolveStatus::InvalidInput);
}

TEST_CASE("A dense block solves a small system and reports a zero pivot as Singular") {
  DenseBlock block;
  std::string why;
  SECTION("a 3-state system, two right-hand sides") {
    block.clear(3, 2);
    const double A[3][3] = {{2, -1, 0}, {-1, 2, -1}, {0, -1, 2}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) block.at(i, j) += A[i][j];
    for (int i = 0; i < 3; ++i) {
      block.rhs(i, 0) = 1.0;
      block.rhs(i, 1) = i;  // A x = (0, 1, 2): x = (1, 2, 2)
    }
    REQUIRE(block.solve(why) == SolveStatus::Converged);
    CHECK(block.rhs(0, 0) == Approx(1.5));
    CHECK(block.rhs(1, 0) == Approx(2.0));
    CHECK(block.rhs(2, 0) == Approx(1.5));
    CHECK(block.rhs(0, 1) == Approx(1.0));
    CHECK(block.rhs(1, 1) == Approx(2.0));
    CHECK(block.rhs(2, 1) == Approx(2.0));
  }
  SECTION("a singular one") {
    block.clear(2, 1);
    block.at(0, 0) = block.at(1, 1) = 1.0;
    block.at(0, 1) = block.at(1, 0) = -1.0;  // rows sum to 0: a closed pair
    REQUIRE(block.solve(why) == SolveStatus::Singular);
    CHECK_THAT(why, Catch::Contains("zero pivot"));
  }
  SECTION("the largest dense size") {
    block.clear(kDenseLimit, 1);
    for (int i = 0; i < kDenseLimit; ++i) {
      block.at(i, i) = 2.0;
      if (i + 1 < kDenseLimit) block.at(i, i + 1) = -1.0;
      block.rhs(i, 0) = 1.0;
    }
    REQUIRE(block.solve(why) == SolveStatus::Converged);
    CHECK(block.rhs(kDenseLimit - 1, 0) == Approx(0.5));
  }
}

TEST_CASE("A system checked once (check_system) solves as a solve that checks it, and still refuses what it must") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(4, 5));
  const TestSystem s = testing::random_blocks(sizes_across_the_threshold(seed), seed, seed * 17);
  const SccResult scc = transient_components(s.Q);
  const CsrView<double> Q(s.Q);
  const SolverKind kind = GENERATE(SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative);
  SolverOptions options;
  options.kind = kind;
  auto checked = check_system(Q, s.exit, scc, options);
  REQUIRE(std::holds_alternative<CheckedSystem>(checked));
  const CheckedSystem& system = std::get<CheckedSystem>(checked);
  const Columns<double> B = columns_of(s.Q.n, 3, seed), C = columns_of(s.Q.n, 1, seed + 7);

  SECTION("the answers and residuals are those of a solve that checks everything itself, bit for bit") {
    for (const bool transposed : {false, true}) {
      const Columns<double>& rhs = transposed ? C : B;
      Columns<double> X, X_checked;
      const SolveResult full = transposed ? solver_of(kind)->solve_transposed(s.Q, s.exit, scc, rhs, X)
                                          : solver_of(kind)->solve(s.Q, s.exit, scc, rhs, X);
      const SolveResult once = transposed ? solver_of(kind)->solve_transposed(system, rhs, X_checked)
                                          : solver_of(kind)->solve(system, rhs, X_checked);
      INFO((transposed ? "transposed" : "forward"));
      REQUIRE(full.ok());
      REQUIRE(once.ok());
      REQUIRE(X_checked == X);
      REQUIRE(once.residual == full.residual);
    }
  }
  SECTION("a right-hand side that is not finite, or of the wrong length, is still refused") {
    Columns<double> bad = B, X;
    bad[1][3] = std::numeric_limits<double>::quiet_NaN();
    SolveResult r = solver_of(kind)->solve(system, bad, X);
    REQUIRE(r.status == SolveStatus::InvalidInput);
    CHECK_THAT(r.detail, Catch::Contains("right-hand side 1, entry 3 is not finite"));
    CHECK(X.empty());
    bad = C;
    bad[0].pop_back();
    r = solver_of(kind)->solve_transposed(system, bad, X);
    REQUIRE(r.status == SolveStatus::InvalidInput);
    CHECK_THAT(r.detail, Catch::Contains("right-hand side 0 has"));
  }
}

TEST_CASE("check_system refuses what a solve would refuse: a closed class, wrong components, a bad row") {
  // States 0 and 1 send everything to each other (a closed class); state 2 leaves.
  CsrMatrix<double> Q{3, {0, 1, 2, 3}, {1, 0, 0}, {1.0, 1.0, 0.5}};
  const std::vector<double> exit{0.0, 0.0, 0.5};
  const SccResult scc = transient_components(Q);
  auto checked = check_system(CsrView<double>(Q), exit, scc, SolverOptions{});
  REQUIRE(std::holds_alternative<SolveResult>(checked));
  CHECK(std::get<SolveResult>(checked).status == SolveStatus::Singular);

  Q.val[2] = 0.25;  // row 2 now sums to 0.75 with its exit
  auto bad_row = check_system(CsrView<double>(Q), exit, scc, SolverOptions{});
  REQUIRE(std::holds_alternative<SolveResult>(bad_row));
  CHECK(std::get<SolveResult>(bad_row).status == SolveStatus::InvalidInput);
  CHECK_THAT(std::get<SolveResult>(bad_row).detail, Catch::Contains("row 2 of Q"));

  CsrMatrix<double> dag{2, {0, 1, 1}, {1}, {0.5}};
  const std::vector<double> dag_exit{0.5, 1.0};
  SccResult wrong = transient_components(dag);
  std::swap(wrong.component[0], wrong.component[1]);  // predecessors first: not a sweep order
  auto misfit = check_system(CsrView<double>(dag), dag_exit, wrong, SolverOptions{});
  REQUIRE(std::holds_alternative<SolveResult>(misfit));
  CHECK_THAT(std::get<SolveResult>(misfit).detail, Catch::Contains("the components given are wrong"));
}

TEST_CASE("The transposed residual is the largest entry of A^T x - b computed densely") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(1, 2, 3));
  const TestSystem s = testing::random_blocks(sizes_across_the_threshold(seed), seed, seed * 13);
  const int n = s.Q.n;
  const Columns<double> X = columns_of(n, 2, seed + 3), B = columns_of(n, 2, seed + 9);
  double worst = 0.0;
  for (std::size_t k = 0; k < 2; ++k) {
    std::vector<long double> r(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) r[i] = -static_cast<long double>(B[k][i]);
    for (int i = 0; i < n; ++i) {
      long double d = s.exit[i];
      for (std::int64_t e = s.Q.row_begin[i]; e < s.Q.row_begin[i + 1]; ++e)
        if (s.Q.col[e] != i) {
          d += s.Q.val[e];
          r[s.Q.col[e]] -= static_cast<long double>(s.Q.val[e]) * X[k][i];
        }
      r[i] += d * X[k][i];
    }
    for (long double v : r) worst = std::max(worst, static_cast<double>(std::fabs(v)));
  }
  const double measured = residual_inf(CsrView<double>(s.Q), s.exit, X, B, true);
  REQUIRE(measured > 0.1);  // random X: far from a solution
  REQUIRE(std::fabs(measured - worst) <= 1e-12 * worst);
  // With A's diagonal given (a CheckedSystem's, as the adjoint solve passes it), the same value, bit
  // for bit, both ways round.
  const std::vector<double> diagonal = system_diagonal(s.Q, s.exit);
  std::vector<double> scratch;
  for (const bool transposed : {false, true})
    CHECK(residual_inf(CsrView<double>(s.Q), s.exit, X, B, transposed, scratch, diagonal.data()) ==
          residual_inf(CsrView<double>(s.Q), s.exit, X, B, transposed));
}

namespace {
// What check_system must say of (Q, exit, scc), from the checks one by one (the order of
// check_before_solve's explaining path): its one-pass check may only be faster.
std::pair<SolveStatus, std::string> checks_one_by_one(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                                      const SccResult& scc, double tolerance) {
  if (auto problem = find_input_problem(Q, exit, {}, tolerance)) return {SolveStatus::InvalidInput, *problem};
  if (auto misfit = components_misfit(Q, scc))
    return {SolveStatus::InvalidInput, "the components given are wrong: " + *misfit};
  if (const int c = find_closed_component(Q, exit, scc); c >= 0)
    return {SolveStatus::Singular, "I - Q is singular: " + describe_component(scc, c) +
                                       " never leave (exit 0 and no transition out): a closed class, not transient"};
  return {SolveStatus::Converged, ""};
}

// Row i of Q replaced by the given entries.
void replace_row(CsrMatrix<double>& Q, int i, const std::vector<int>& cols, const std::vector<double>& vals) {
  const auto first = Q.row_begin[i], last = Q.row_begin[i + 1];
  Q.col.erase(Q.col.begin() + first, Q.col.begin() + last);
  Q.val.erase(Q.val.begin() + first, Q.val.begin() + last);
  Q.col.insert(Q.col.begin() + first, cols.begin(), cols.end());
  Q.val.insert(Q.val.begin() + first, vals.begin(), vals.end());
  const auto shift = static_cast<std::int64_t>(cols.size()) - (last - first);
  for (int k = i + 1; k <= Q.n; ++k) Q.row_begin[k] += shift;
}

// The first entry of row i that goes to another state.
std::int64_t entry_out_of(const CsrMatrix<double>& Q, int i) {
  for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
    if (Q.col[e] != i) return e;
  return -1;
}
}  // namespace

TEST_CASE("check_system's one pass says what the input check, the components' check and the closed-class test say one by one") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(1, 2, 3));
  const TestSystem base = testing::random_blocks({1, 1, 3, 1, 2, 1, 1}, seed, seed * 5);
  CsrMatrix<double> Q = base.Q;
  std::vector<double> exit = base.exit;
  SccResult scc = transient_components(Q);
  const int n = Q.n;
  const int single = scc.members(scc.component[0])[0] == 0 && scc.size(scc.component[0]) == 1 ? 0 : n - 1;
  REQUIRE(scc.size(scc.component[static_cast<std::size_t>(single)]) == 1);
  const std::int64_t out = entry_out_of(Q, single);
  bool recompute = true;  // the mutation keeps the structure: the components of the mutated Q are given
  const std::string what = GENERATE(as<std::string>{}, "none", "negative entry", "NaN entry", "infinite entry",
                                    "column below 0", "column n", "row sum off", "negative exit", "minus zero",
                                    "explicit zero to a later component", "closed single state",
                                    "closed single state without entries", "closed pair", "components reversed", "tolerance NaN");
  INFO(what << ", seed " << seed);
  double tolerance = SolverOptions{}.row_sum_tolerance;
  if (what == "negative entry" && out >= 0) {
    exit[single] += 2 * Q.val[out];
    Q.val[out] = -Q.val[out];
  } else if (what == "NaN entry") {
    Q.val[0] = std::numeric_limits<double>::quiet_NaN();
    recompute = false;
  } else if (what == "infinite entry") {
    Q.val[1] = std::numeric_limits<double>::infinity();
    recompute = false;
  } else if (what == "column below 0") {
    Q.col[2] = -1;
    recompute = false;
  } else if (what == "column n") {
    Q.col[Q.col.size() - 1] = n;
    recompute = false;
  } else if (what == "row sum off") {
    exit[1] += 0.25;
  } else if (what == "negative exit") {
    exit[0] = -exit[0] - 0.5;
  } else if (what == "minus zero" && out >= 0) {  // -0.0 is no transition, and a valid entry
    exit[single] += Q.val[out];
    Q.val[out] = -0.0;
  } else if (what == "explicit zero to a later component") {
    // State `single` gets a zero entry towards the last component's... first state of a later one.
    const int later = scc.component[static_cast<std::size_t>(single)] + 1 < scc.count
                          ? scc.members(scc.component[static_cast<std::size_t>(single)] + 1)[0]
                          : -1;
    if (later >= 0) {
      Q.col.insert(Q.col.begin() + Q.row_begin[single], later);
      Q.val.insert(Q.val.begin() + Q.row_begin[single], 0.0);
      for (int i = single + 1; i <= n; ++i) ++Q.row_begin[static_cast<std::size_t>(i)];
    }
  } else if (what == "closed single state") {  // everything of `single` stays on itself
    replace_row(Q, single, {single}, {1.0});
    exit[single] = 0.0;
  } else if (what == "closed single state without entries") {  // an empty row and no exit
    replace_row(Q, single, {}, {});
    exit[single] = 0.0;
    tolerance = 1.0;  // its row sums to 0
  } else if (what == "closed pair") {  // the component of 2 states keeps everything
    for (int c = 0; c < scc.count; ++c)
      if (scc.size(c) == 2)
        for (const int i : scc.members(c)) {
          const int other = scc.members(c)[0] == i ? scc.members(c)[1] : scc.members(c)[0];
          double kept = exit[i];
          for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
            if (scc.component[Q.col[e]] != c) {
              kept += Q.val[e];
              Q.val[e] = 0.0;
            }
          exit[i] = 0.0;
          Q.val[Q.row_begin[i]] += kept;  // onto an entry inside the pair (the ring's edge first)
          REQUIRE(scc.component[Q.col[Q.row_begin[i]]] == c);
          (void)other;
        }
  } else if (what == "components reversed") {
    for (int i = 0; i < n; ++i) scc.component[i] = scc.count - 1 - scc.component[i];
    std::vector<std::int64_t> begin{0};
    std::vector<int> states;
    SccResult original = transient_components(Q);
    for (int c = original.count - 1; c >= 0; --c) {
      for (int i : original.members(c)) states.push_back(i);
      begin.push_back(static_cast<std::int64_t>(states.size()));
    }
    scc.states = states;
    scc.begin = begin;
    recompute = false;
  } else if (what == "tolerance NaN") {
    tolerance = std::numeric_limits<double>::quiet_NaN();
  }
  if (recompute) scc = transient_components(Q);
  SolverOptions options;
  options.row_sum_tolerance = tolerance;
  const auto expected = checks_one_by_one(Q, exit, scc, tolerance);
  const auto checked = check_system(CsrView<double>(Q), exit, scc, options);
  if (expected.first == SolveStatus::Converged) {
    REQUIRE(std::holds_alternative<CheckedSystem>(checked));
    // The diagonal it keeps for the solves is system_diagonal's, bit for bit, whether the one pass
    // said yes or the checks one by one did ("minus zero").
    CHECK(std::get<CheckedSystem>(checked).diagonal() == system_diagonal(Q, exit));
  } else {
    REQUIRE(std::holds_alternative<SolveResult>(checked));
    CHECK(std::get<SolveResult>(checked).status == expected.first);
    CHECK(std::get<SolveResult>(checked).detail == expected.second);
  }
  if (what == "none" || what == "minus zero" || what == "explicit zero to a later component")
    CHECK(expected.first == SolveStatus::Converged);  // the valid mutations stay valid
  if (what.starts_with("closed")) CHECK(expected.first == SolveStatus::Singular);
}

TEST_CASE("The forward sweep's residual, measured as it solves, is residual_inf of its answer, bit for bit") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(1, 2, 3));
  const int columns = GENERATE(1, 2, 3, 5);  // 1 and 3 at compile time, the others not
  const bool chain = GENERATE(false, true);
  const TestSystem s = chain ? testing::random_system(3000, 1, seed)
                             : testing::random_blocks(sizes_across_the_threshold(seed), seed, seed * 11);
  const Columns<double> B = columns_of(s.Q.n, columns, seed);
  const SccResult scc = transient_components(s.Q);
  INFO("seed " << seed << ", " << columns << " columns" << (chain ? ", a DAG" : ", blocks"));
  for (const bool given : {false, true}) {
    Columns<double> X;
    const auto solver = solver_of(SolverKind::Topological);
    const SolveResult r = given ? solver->solve(s.Q, s.exit, scc, B, X) : solver->solve(s.Q, s.exit, B, X);
    REQUIRE(r.ok());
    CHECK(r.residual == residual_inf(CsrView<double>(s.Q), s.exit, X, B, false));
    CHECK(r.residual > 0.0);  // a measured residual, not a default
  }
}
