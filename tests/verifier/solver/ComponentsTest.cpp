// Tests of the strongly connected components: the numbering Boost really produces (successors first)
// and the exact closed-class test, both against brute-force reachability.
#include "RandomSystems.hpp"
#include "verifier/solver/Components.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mrsc::solver;

namespace {
// reach[i][j]: j reachable from i along entries Q_ij ≠ 0 (reflexive), by Floyd–Warshall.
std::vector<std::vector<bool>> reachability(const CsrMatrix<double>& Q) {
  std::vector<std::vector<bool>> reach(Q.n, std::vector<bool>(Q.n, false));
  for (int i = 0; i < Q.n; ++i) {
    reach[i][i] = true;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.val[e] != 0) reach[i][Q.col[e]] = true;
  }
  for (int k = 0; k < Q.n; ++k)
    for (int i = 0; i < Q.n; ++i)
      if (reach[i][k])
        for (int j = 0; j < Q.n; ++j)
          if (reach[k][j]) reach[i][j] = true;
  return reach;
}

CsrMatrix<double> random_graph(int n, double density, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution edge(density);
  CsrMatrix<double> Q{n, {0}, {}, {}};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (edge(rng)) {
        Q.col.push_back(j);
        Q.val.push_back(1.0 / n);
      }
    Q.row_begin.push_back(Q.nonzeros());
  }
  return Q;
}
}  // namespace

TEST_CASE("Strong components are exactly the mutually reachable states, numbered successors first") {
  const auto seed = GENERATE(range(1, 21));
  const double density = GENERATE(0.02, 0.06, 0.15);
  const CsrMatrix<double> Q = random_graph(40, density, static_cast<std::uint64_t>(seed));
  const SccResult scc = transient_components(Q);
  const auto reach = reachability(Q);

  for (int i = 0; i < Q.n; ++i)
    for (int j = 0; j < Q.n; ++j) {
      INFO("states " << i << " and " << j);
      REQUIRE((scc.component[i] == scc.component[j]) == (reach[i][j] && reach[j][i]));
      // Successors first: whatever i reaches outside its own component has a smaller number.
      if (reach[i][j] && scc.component[i] != scc.component[j]) REQUIRE(scc.component[j] < scc.component[i]);
    }
  std::int64_t listed = 0;
  for (int c = 0; c < scc.count; ++c)
    for (int i : scc.members(c)) {
      REQUIRE(scc.component[i] == c);
      ++listed;
    }
  REQUIRE(listed == Q.n);
}

TEST_CASE("A chain with self-loops has one component per state") {
  const auto system = testing::random_system(500, 1, 7);
  const SccResult scc = transient_components(system.Q);
  REQUIRE(scc.count == 500);
  REQUIRE(scc.largest() == 1);
}

TEST_CASE("A closed class is found exactly, and only when nothing leaks from it") {
  // 0 → 1 ↔ 2, and 3 ↔ 4 with exit only at 4.
  CsrMatrix<double> Q{5, {0, 1, 2, 3, 4, 5}, {1, 2, 1, 4, 3}, {0.5, 1.0, 1.0, 1.0, 0.5}};
  std::vector<double> exit{0.5, 0.0, 0.0, 0.0, 0.5};
  const SccResult scc = transient_components(Q);
  const int closed = find_closed_component(Q, exit, scc);
  REQUIRE(closed >= 0);
  REQUIRE(scc.size(closed) == 2);
  REQUIRE(scc.component[1] == closed);
  REQUIRE(describe_component(scc, closed) == "transient states {1, 2} (2 states)");

  SECTION("a tiny exit anywhere in the class opens it") {
    Q.val[2] = 1.0 - 1e-300;
    exit[2] = 1e-300;
    REQUIRE(find_closed_component(Q, exit, transient_components(Q)) == -1);
  }
  SECTION("an explicit zero entry is not a way out") {
    Q = CsrMatrix<double>{2, {0, 2, 2}, {0, 1}, {1.0, 0.0}};  // state 0: stays surely, "goes" to 1 with 0
    exit = {0.0, 1.0};
    const SccResult s = transient_components(Q);
    REQUIRE(find_closed_component(Q, exit, s) == s.component[0]);
  }
}
