// Strongly connected components by boost::strong_components, regrouped successors first, and the
// closed-class test. See Components.hpp.
#include "verifier/solver/Components.hpp"

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/strong_components.hpp>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace mrsc::solver {

namespace {
bool is_zero(double v) { return v == 0.0; }
bool is_zero(const mpq_class& v) { return sgn(v) == 0; }
}  // namespace

int SccResult::largest() const {
  int best = 0;
  for (int c = 0; c < count; ++c) best = std::max(best, size(c));
  return best;
}

template <class Scalar>
SccResult transient_components(const CsrMatrix<Scalar>& Q) {
  using Graph = boost::compressed_sparse_row_graph<boost::directedS>;
  const int n = Q.n;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(Q.col.size());
  for (int i = 0; i < n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.col[e] != i && !is_zero(Q.val[e])) edges.emplace_back(i, Q.col[e]);
  // Rows are visited in order, so the edges are sorted by source, which this constructor requires.
  const Graph graph(boost::edges_are_sorted, edges.begin(), edges.end(), static_cast<std::size_t>(n));

  SccResult scc;
  scc.component.assign(n, 0);
  scc.count = boost::strong_components(
      graph, boost::make_iterator_property_map(scc.component.begin(), boost::get(boost::vertex_index, graph)));

  for (const auto& [i, j] : edges)
    if (scc.component[j] > scc.component[i])
      throw std::logic_error("boost::strong_components numbered a successor component after its predecessor");

  // Group the states by component (a counting sort keeps each component's states ascending).
  scc.begin.assign(scc.count + 1, 0);
  for (int i = 0; i < n; ++i) ++scc.begin[scc.component[i] + 1];
  for (int c = 0; c < scc.count; ++c) scc.begin[c + 1] += scc.begin[c];
  scc.states.resize(n);
  std::vector<std::int64_t> next(scc.begin.begin(), scc.begin.end() - 1);
  for (int i = 0; i < n; ++i) scc.states[next[scc.component[i]]++] = i;
  return scc;
}

template <class Scalar>
int find_closed_component(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc) {
  for (int c = 0; c < scc.count; ++c) {
    bool leaks = false;
    for (int i : scc.members(c)) {
      if (!is_zero(exit[i])) leaks = true;
      for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1] && !leaks; ++e)
        if (scc.component[Q.col[e]] != c && !is_zero(Q.val[e])) leaks = true;
      if (leaks) break;
    }
    if (!leaks) return c;
  }
  return -1;
}

std::string describe_component(const SccResult& scc, int c) {
  constexpr int kShown = 10;
  std::string text = "transient states {";
  int shown = 0;
  for (int i : scc.members(c)) {
    if (shown == kShown) {
      text += ", ...";
      break;
    }
    if (shown++ > 0) text += ", ";
    text += std::to_string(i);
  }
  const int size = scc.size(c);
  return text + "} (" + std::to_string(size) + (size == 1 ? " state)" : " states)");
}

template SccResult transient_components(const CsrMatrix<double>&);
template SccResult transient_components(const CsrMatrix<mpq_class>&);
template int find_closed_component(const CsrMatrix<double>&, const std::vector<double>&, const SccResult&);
template int find_closed_component(const CsrMatrix<mpq_class>&, const std::vector<mpq_class>&, const SccResult&);

}  // namespace mrsc::solver
