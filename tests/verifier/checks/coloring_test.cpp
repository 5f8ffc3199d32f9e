// The greedy and exact colourings against an independent brute force (every partition of the
// vertices) on random small graphs, on graphs with known chromatic numbers, and under a time limit.
#include "support/LargeModels.hpp"
#include "mrsc/verifier/checks/Coloring.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>

using namespace mrsc;

namespace {

// The chromatic number by enumerating every partition of the vertices as a restricted growth string
// (vertex v joins one of the blocks of vertices < v, or opens a new one): Bell(n) partitions.
int brute_force_chromatic(const UndirectedGraph& g) {
  if (g.n == 0) return 0;
  std::vector<int> block(static_cast<std::size_t>(g.n), 0);
  int best = g.n;
  auto rec = [&](auto&& self, int v, int blocks) -> void {
    if (blocks >= best) return;
    if (v == g.n) {
      best = blocks;
      return;
    }
    for (int b = 0; b <= blocks; ++b) {
      bool ok = true;
      for (int w : g.adjacency[static_cast<std::size_t>(v)])
        if (w < v && block.at(static_cast<std::size_t>(w)) == b) ok = false;
      if (!ok) continue;
      block[static_cast<std::size_t>(v)] = b;
      self(self, v + 1, b == blocks ? blocks + 1 : blocks);
    }
  };
  rec(rec, 0, 0);
  return best;
}

// A small deterministic generator (xorshift), so the graphs are the same everywhere.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  bool coin(int percent) { return static_cast<int>(next() % 100) < percent; }
};

UndirectedGraph random_graph(Rng& rng, int n, int percent) {
  UndirectedGraph g(n);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (rng.coin(percent)) g.add_edge(a, b);
  return g;
}

UndirectedGraph mycielski(const UndirectedGraph& g) {
  const int n = g.n;
  UndirectedGraph h(2 * n + 1);
  for (int v = 0; v < n; ++v)
    for (int w : g.adjacency[static_cast<std::size_t>(v)])
      if (v < w) {
        h.add_edge(v, w);
        h.add_edge(v, n + w);
        h.add_edge(w, n + v);
      }
  for (int v = 0; v < n; ++v) h.add_edge(n + v, 2 * n);
  return h;
}

// Mycielski graphs: triangle-free (clique bound 2) with chromatic number k.
UndirectedGraph mycielski_k(int k) {
  UndirectedGraph g(2);
  g.add_edge(0, 1);
  for (int i = 2; i < k; ++i) g = mycielski(g);
  return g;
}

// The 6-vertex graph of examples/checks/interference.yaml: chromatic number 3, greedy uses 4.
UndirectedGraph greedy_trap() {
  UndirectedGraph g(6);
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 2}, {0, 3}, {0, 4}, {1, 3}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {2, 5}, {3, 5}})
    g.add_edge(a, b);
  return g;
}

}  // namespace

TEST_CASE("the exact colouring finds the chromatic number of 600 random graphs, as the brute force does", "[checks][coloring]") {
  Rng rng{0x9e3779b97f4a7c15ull};
  int greedy_worse = 0;
  for (int i = 0; i < 600; ++i) {
    int n = 1 + static_cast<int>(rng.next() % 9);
    int density = 10 + static_cast<int>(rng.next() % 80);
    UndirectedGraph g = random_graph(rng, n, density);
    INFO("graph " << i << ": " << n << " vertices, " << g.edge_count() << " edges");
    int chi = brute_force_chromatic(g);
    Coloring e = color_exact(g, 10.0);
    CHECK(e.colors == chi);
    CHECK(e.proved_optimal);
    CHECK_FALSE(e.timed_out);
    CHECK(is_proper_coloring(g, e.color));
    CHECK(e.lower_bound <= chi);
    Coloring gr = color_greedy(g);
    CHECK(is_proper_coloring(g, gr.color));
    CHECK(gr.colors >= chi);
    if (gr.proved_optimal) CHECK(gr.colors == chi);
    greedy_worse += gr.colors > chi ? 1 : 0;
  }
  CHECK(greedy_worse > 0);  // the random graphs include some where greedy is not optimal
}

TEST_CASE("greedy smallest-last uses 4 colours on a 3-chromatic graph; the exact colouring proves 3", "[checks][coloring]") {
  UndirectedGraph g = greedy_trap();
  REQUIRE(brute_force_chromatic(g) == 3);
  Coloring gr = color_greedy(g);
  CHECK(gr.colors == 4);
  CHECK_FALSE(gr.proved_optimal);
  Coloring e = color_exact(g, 10.0);
  CHECK(e.colors == 3);
  CHECK(e.proved_optimal);
  CHECK(e.lower_bound == 3);  // the triangle 0-2-3
}

TEST_CASE("Mycielski graphs need k colours although they have no triangle; the search proves it", "[checks][coloring]") {
  for (int k = 3; k <= 5; ++k) {
    INFO("k = " << k);
    UndirectedGraph g = mycielski_k(k);
    Coloring e = color_exact(g, 30.0);
    CHECK(e.colors == k);
    CHECK(e.lower_bound == 2);
    CHECK(e.proved_optimal);
    CHECK(is_proper_coloring(g, e.color));
  }
}

TEST_CASE("the exact colouring honours its time limit and then reports the best found, not proved", "[checks][coloring]") {
  UndirectedGraph g = mycielski_k(7);  // 95 vertices, chromatic number 7, clique bound 2: far out of reach
  auto t0 = std::chrono::steady_clock::now();
  Coloring e = color_exact(g, 0.2);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seconds < 2.0);
  CHECK(e.timed_out);
  CHECK_FALSE(e.proved_optimal);
  CHECK(e.colors >= 7);
  CHECK(is_proper_coloring(g, e.color));

  Coloring none = color_exact(g, 0.0);  // no search at all: the greedy start
  CHECK_FALSE(none.proved_optimal);
  CHECK(is_proper_coloring(g, none.color));
}

TEST_CASE("colours are numbered by first appearance and trivial graphs are handled", "[checks][coloring]") {
  Coloring empty = color_exact(UndirectedGraph(0), 1.0);
  CHECK(empty.colors == 0);
  CHECK(empty.proved_optimal);
  Coloring isolated = color_exact(UndirectedGraph(4), 1.0);
  CHECK(isolated.colors == 1);
  CHECK(isolated.color == std::vector<int>{0, 0, 0, 0});
  CHECK(isolated.proved_optimal);
  UndirectedGraph k4(4);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) k4.add_edge(a, b);
  for (const Coloring& c : {color_greedy(k4), color_exact(k4, 1.0)}) {
    CHECK(c.colors == 4);
    CHECK(c.color == std::vector<int>{0, 1, 2, 3});
    CHECK(c.proved_optimal);
  }
  UndirectedGraph g(3);
  g.add_edge(0, 0);  // loops and repeated edges are ignored
  g.add_edge(0, 1);
  g.add_edge(1, 0);
  CHECK(g.edge_count() == 1);
}

TEST_CASE("the exact colouring of a 4001-vertex odd cycle runs on a small stack (issue 12, defect 1)", "[coloring][scale]") {
  // Greedy gives 3 colours, the clique bound is 2: the search goes one level per vertex trying 2
  // (each level costs a scan of the vertices, so the cycle is kept short and the stack small).
  const int n = 4001;
  UndirectedGraph g(n);
  for (int v = 0; v < n; ++v) g.add_edge(v, (v + 1) % n);
  Coloring c;
  mrsc::test::run_with_small_stack([&] { c = color_exact(g, 60.0); }, 192 << 10);
  CHECK(c.colors == 3);
  CHECK(c.proved_optimal);
}
