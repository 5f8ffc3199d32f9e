// The greedy colouring through Boost.Graph (smallest-last order, then sequential colouring), the
// graph helpers and the greedy clique bound of verifier/checks/Coloring.hpp.
#include "mrsc/verifier/checks/Coloring.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/sequential_vertex_coloring.hpp>
#include <boost/property_map/shared_array_property_map.hpp>  // smallest_last_ordering.hpp needs it, 1.74 does not include it
#include <boost/graph/smallest_last_ordering.hpp>

#include <algorithm>
#include <numeric>

namespace mrsc {

namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }
}  // namespace

void UndirectedGraph::add_edge(int a, int b) {
  if (a == b || has_edge(a, b)) return;
  auto& la = adjacency[z(a)];
  auto& lb = adjacency[z(b)];
  la.insert(std::lower_bound(la.begin(), la.end(), b), b);
  lb.insert(std::lower_bound(lb.begin(), lb.end(), a), a);
}

bool UndirectedGraph::has_edge(int a, int b) const {
  const auto& la = adjacency[z(a)];
  return std::binary_search(la.begin(), la.end(), b);
}

int UndirectedGraph::edge_count() const {
  std::size_t d = 0;
  for (const auto& l : adjacency) d += l.size();
  return static_cast<int>(d / 2);
}

bool is_proper_coloring(const UndirectedGraph& g, const std::vector<int>& color) {
  if (static_cast<int>(color.size()) != g.n) return false;
  for (int v = 0; v < g.n; ++v) {
    if (color[z(v)] < 0) return false;
    for (int w : g.adjacency[z(v)])
      if (color[z(v)] == color[z(w)]) return false;
  }
  return true;
}

std::vector<int> greedy_clique(const UndirectedGraph& g) {
  std::vector<int> order(z(g.n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return g.adjacency[z(a)].size() > g.adjacency[z(b)].size(); });
  std::vector<int> best;
  for (int start : order) {
    if (g.adjacency[z(start)].size() + 1 <= best.size()) break;  // cannot beat the best any more
    std::vector<int> clique{start};
    for (int v : order)
      if (v != start && std::all_of(clique.begin(), clique.end(), [&](int u) { return g.has_edge(u, v); })) clique.push_back(v);
    if (clique.size() > best.size()) best = clique;
  }
  return best;
}

void canonicalize(Coloring& coloring) {
  std::vector<int> map;
  int next = 0;
  for (int& c : coloring.color) {
    if (static_cast<std::size_t>(c) >= map.size()) map.resize(z(c) + 1, -1);
    if (map[z(c)] < 0) map[z(c)] = next++;
    c = map[z(c)];
  }
  coloring.colors = next;
}

Coloring color_greedy(const UndirectedGraph& g) {
  if (g.n == 0) {  // Boost's smallest-last ordering assumes at least one vertex
    Coloring none;
    none.proved_optimal = true;
    return none;
  }
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  Graph bg(z(g.n));
  for (int v = 0; v < g.n; ++v)
    for (int w : g.adjacency[z(v)])
      if (v < w) boost::add_edge(z(v), z(w), bg);

  std::vector<Vertex> order = boost::smallest_last_vertex_ordering(bg);
  std::vector<std::size_t> color_vec(z(g.n), 0);
  auto color_map = boost::make_iterator_property_map(color_vec.begin(), boost::get(boost::vertex_index, bg));
  auto order_map = boost::make_iterator_property_map(order.begin(), boost::identity_property_map(), boost::graph_traits<Graph>::null_vertex());
  boost::sequential_vertex_coloring(bg, order_map, color_map);

  Coloring out;
  out.color.assign(color_vec.begin(), color_vec.end());
  canonicalize(out);
  out.lower_bound = static_cast<int>(greedy_clique(g).size());
  out.proved_optimal = out.colors == out.lower_bound;
  return out;
}

}  // namespace mrsc
