// Tests of the strongly connected components: Tarjan's search against brute-force reachability and
// against boost::strong_components, the solver's shortcut, the fit check and the closed-class test.
#include "RandomSystems.hpp"
#include "mrsc/verifier/solver/Components.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace mrsc::solver;

namespace {
struct TestSystemShape {
  int block;
  bool ordered;  // random_system with block 1 leads only to later states
};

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

// A sparse random graph for sizes where the dense one above is too big: `degree` edges per state,
// most to nearby states (so that long paths and many mid-sized components form), some anywhere, and
// some explicit zeros (not edges).
CsrMatrix<double> sparse_graph(int n, int degree, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> near(-3, 8), anywhere(0, n - 1), kind(0, 9);
  CsrMatrix<double> Q{n, {0}, {}, {}};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < degree; ++k) {
      const int pick = kind(rng);
      const int j = pick == 0 ? anywhere(rng) : std::clamp(i + near(rng), 0, n - 1);
      Q.col.push_back(j);
      Q.val.push_back(pick == 1 ? 0.0 : 0.5 / degree);
    }
    Q.row_begin.push_back(Q.nonzeros());
  }
  return Q;
}

// boost::strong_components on the same edges: the independent reference for the search.
std::vector<int> boost_components(const CsrMatrix<double>& Q, int& count) {
  boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS> graph(static_cast<std::size_t>(Q.n));
  for (int i = 0; i < Q.n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.col[e] != i && Q.val[e] != 0) boost::add_edge(i, Q.col[e], graph);
  std::vector<int> component(static_cast<std::size_t>(Q.n));
  count = boost::strong_components(graph, component.data());
  return component;
}

// The states of Q with the given ones removed, as a sub-block is taken (kept states renumbered in order).
CsrMatrix<double> without_states(const CsrMatrix<double>& Q, const std::vector<bool>& removed) {
  std::vector<int> index(Q.n, -1);
  int next = 0;
  for (int i = 0; i < Q.n; ++i)
    if (!removed[i]) index[i] = next++;
  CsrMatrix<double> K{next, {0}, {}, {}};
  for (int i = 0; i < Q.n; ++i) {
    if (removed[i]) continue;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (index[Q.col[e]] >= 0) {
        K.col.push_back(index[Q.col[e]]);
        K.val.push_back(Q.val[e]);
      }
    K.row_begin.push_back(K.nonzeros());
  }
  return K;
}

// Every edge goes to the same or a smaller component, and every state is listed once, ascending.
void require_successors_first(const CsrMatrix<double>& Q, const SccResult& scc) {
  for (int i = 0; i < Q.n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.val[e] != 0) REQUIRE(scc.component[Q.col[e]] <= scc.component[i]);
  std::int64_t listed = 0;
  for (int c = 0; c < scc.count; ++c) {
    const auto members = scc.members(c);
    REQUIRE(std::is_sorted(members.begin(), members.end()));
    for (int i : members) REQUIRE(scc.component[i] == c);
    listed += static_cast<std::int64_t>(members.size());
  }
  REQUIRE(listed == Q.n);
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

TEST_CASE("Tarjan's search finds exactly boost::strong_components, with the same numbering") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(range(1, 11)));
  const int n = GENERATE(1, 7, 300, 5000);
  const int degree = GENERATE(1, 2, 4);
  const CsrMatrix<double> Q = sparse_graph(n, degree, seed);
  int boost_count = 0;
  const std::vector<int> expected = boost_components(Q, boost_count);
  const SccResult scc = transient_components(Q);
  INFO("n = " << n << ", degree " << degree << ", seed " << seed << ": " << scc.count << " components");
  REQUIRE(scc.count == boost_count);
  REQUIRE(scc.component == expected);  // Boost's DFS takes roots and edges in index order too
  require_successors_first(Q, scc);
  REQUIRE(components_misfit(Q, scc) == std::nullopt);
}

TEST_CASE("The search needs no recursion: a path of a million states is a million components") {
  const int n = 1000000;
  CsrMatrix<double> Q{n, {0}, {}, {}};
  for (int i = 0; i < n; ++i) {
    Q.col.push_back((i + 1) % n);  // a ring: one component of n states, found at depth n
    Q.val.push_back(0.5);
    Q.row_begin.push_back(Q.nonzeros());
  }
  SccResult scc = transient_components(Q);
  REQUIRE(scc.count == 1);
  REQUIRE(scc.largest() == n);

  Q.val.back() = 0.0;  // cut the ring: a path, every state its own component
  scc = transient_components(Q);
  REQUIRE(scc.count == n);
  REQUIRE(scc.component[0] == n - 1);  // the start finishes last
  require_successors_first(Q, scc);
}

TEST_CASE("For a solve, states already in topological order are numbered without a search") {
  const TestSystemShape shape = GENERATE(TestSystemShape{1, true}, TestSystemShape{6, false});
  const auto system = testing::random_system(400, shape.block, 3);
  SccResult scc;
  SccWorkspace workspace;
  solve_order_components(view_of(system.Q), scc, workspace);
  const SccResult tarjan = transient_components(system.Q);
  require_successors_first(system.Q, scc);
  REQUIRE(scc.count == tarjan.count);
  for (int c = 0; c < scc.count; ++c) {  // the same partition
    const int t = tarjan.component[scc.members(c)[0]];
    REQUIRE(std::equal(scc.members(c).begin(), scc.members(c).end(), tarjan.members(t).begin(), tarjan.members(t).end()));
  }
  if (shape.ordered)
    for (int i = 0; i < system.Q.n; ++i) REQUIRE(scc.component[i] == system.Q.n - 1 - i);
}

TEST_CASE("Components of a sub-block are the components of the whole without the removed ones") {
  const auto seed = static_cast<std::uint64_t>(GENERATE(range(1, 9)));
  const CsrMatrix<double> Q = sparse_graph(600, 2, seed);
  const SccResult scc = transient_components(Q);
  std::mt19937_64 rng(seed);
  std::vector<char> drop(static_cast<std::size_t>(scc.count));
  for (auto& d : drop) d = rng() % 3 == 0;  // any components, not only closed ones
  std::vector<bool> removed(Q.n);
  for (int i = 0; i < Q.n; ++i) removed[i] = drop[static_cast<std::size_t>(scc.component[i])];
  const CsrMatrix<double> kept = without_states(Q, removed);

  const SccResult restricted = restrict_components(scc, drop);
  require_successors_first(kept, restricted);
  REQUIRE(components_misfit(kept, restricted) == std::nullopt);
  int boost_count = 0;
  const std::vector<int> expected = boost_components(kept, boost_count);
  REQUIRE(restricted.count == boost_count);
  for (int i = 0; i < kept.n; ++i)
    for (int j = 0; j < kept.n; j += 37)
      REQUIRE((restricted.component[i] == restricted.component[j]) == (expected[i] == expected[j]));
}

TEST_CASE("Components that are not exactly those of Q do not fit, and say why") {
  const auto system = testing::random_system(200, 5, 17);
  const SccResult scc = transient_components(system.Q);
  REQUIRE(components_misfit(system.Q, scc) == std::nullopt);

  SECTION("another size") {
    const auto other = testing::random_system(201, 5, 17);
    CHECK_THAT(components_misfit(other.Q, scc).value_or(""), Catch::Contains("another size"));
  }
  SECTION("an edge against the order") {
    CsrMatrix<double> Q = system.Q;
    Q.col[Q.row_begin[Q.n - 1]] = 0;  // the last state (a sink component) now leads back to the first
    CHECK_THAT(components_misfit(Q, scc).value_or(""), Catch::Contains("goes to a later component"));
  }
  SECTION("a state listed twice") {
    SccResult broken = scc;
    const int c = broken.component[1];
    if (broken.size(c) > 1) broken.states[broken.begin[c] + 1] = broken.states[broken.begin[c]];
    else broken.states[broken.begin[c]] = 0;
    REQUIRE(components_misfit(system.Q, broken).has_value());
  }
}

TEST_CASE("Two components merged into one do not fit, though every edge respects the order") {
  // 0 ↔ 1 and 2 ↔ 3, with 1 → 2: two components; listed as one of four states they are not strongly
  // connected (nothing leads from {2, 3} back to {0, 1}).
  const CsrMatrix<double> Q{4, {0, 1, 3, 4, 5}, {1, 0, 2, 3, 2}, {0.5, 0.25, 0.25, 0.5, 0.5}};
  const SccResult scc = transient_components(Q);
  REQUIRE(scc.count == 2);
  REQUIRE(components_misfit(Q, scc) == std::nullopt);
  SccResult merged;
  merged.count = 1;
  merged.component = {0, 0, 0, 0};
  merged.begin = {0, 4};
  merged.states = {0, 1, 2, 3};
  CHECK_THAT(components_misfit(Q, merged).value_or(""), Catch::Contains("is not strongly connected"));

  SECTION("and a component that loses the edge holding it together no longer fits either") {
    CsrMatrix<double> cut = Q;
    cut.val[4] = 0.0;  // 3 → 2 becomes an explicit zero: {2, 3} falls apart
    CHECK_THAT(components_misfit(cut, scc).value_or(""), Catch::Contains("is not strongly connected"));
  }
}
