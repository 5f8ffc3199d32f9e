// Vertex colouring of a small undirected graph: Boost.Graph's greedy smallest-last colouring, and an
// exact DSATUR branch and bound (Brélaz 1979) with a time limit. Used for Eq. 4.1's messages.
#pragma once

#include <vector>

namespace mrsc {

// A simple undirected graph on vertices 0..n-1 (no loops, no parallel edges).
struct UndirectedGraph {
  int n = 0;
  std::vector<std::vector<int>> adjacency;  // sorted, no duplicates

  explicit UndirectedGraph(int vertices = 0) : n(vertices), adjacency(static_cast<std::size_t>(vertices)) {}
  void add_edge(int a, int b);  // ignores a == b and an edge already there
  bool has_edge(int a, int b) const;
  int edge_count() const;
};

struct Coloring {
  std::vector<int> color;       // per vertex, 0..colors-1; renumbered by first appearance in vertex order
  int colors = 0;               // the number of colours used
  bool proved_optimal = false;  // colors is the chromatic number (it meets a proved lower bound)
  int lower_bound = 0;          // a proved lower bound on the chromatic number (a clique found)
  bool timed_out = false;       // color_exact: the time limit stopped the search
  long long nodes = 0;          // color_exact: search nodes explored
};

// Greedy: boost::sequential_vertex_coloring in the order of boost::smallest_last_vertex_ordering.
// O(V + E). proved_optimal only when it meets the greedy clique lower bound.
Coloring color_greedy(const UndirectedGraph& g);

// Exact: DSATUR branch and bound, started from the better of the greedy colouring and a DSATUR
// greedy pass, pruned by the best found so far, stopped early when it meets the clique bound. When
// time_limit_seconds runs out it returns the best colouring found with proved_optimal = false
// (unless that meets the lower bound). time_limit_seconds <= 0 means no search beyond the start.
Coloring color_exact(const UndirectedGraph& g, double time_limit_seconds);

// Renumbers the colours by first appearance in vertex order (vertex 0 gets colour 0) and sets colors.
void canonicalize(Coloring& coloring);

// Whether `color` is a proper colouring of g (every edge has two colours, every colour in range).
bool is_proper_coloring(const UndirectedGraph& g, const std::vector<int>& color);

// A clique found greedily (vertices by decreasing degree, each extended greedily): a lower bound.
std::vector<int> greedy_clique(const UndirectedGraph& g);

}  // namespace mrsc
