// Strongly connected components by an iterative Tarjan search on the CSR matrix itself (no edge list,
// no graph copy), the solver's shortcut for ordered chains, the exact fit check, the closed-class test.
#include "mrsc/verifier/solver/Components.hpp"

#include <algorithm>

namespace mrsc::solver {

namespace {
bool is_zero(double v) { return v == 0.0; }
bool is_zero(const mpq_class& v) { return sgn(v) == 0; }

// Every edge goes from a state to a later one: then every state is a component of its own.
bool in_topological_order(const CsrView<double>& Q) {
  for (int i = 0; i < Q.n; ++i)
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (Q.col[e] < i && Q.val[e] != 0.0) return false;
  return true;
}

void number_in_reverse(int n, SccResult& out) {
  out.count = n;
  out.component.resize(n);
  out.states.resize(n);
  out.begin.resize(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    out.component[i] = n - 1 - i;
    out.states[n - 1 - i] = i;
  }
  for (int c = 0; c <= n; ++c) out.begin[c] = c;
}

// Tarjan's search. index[v] is −1 before v is discovered, its discovery number while its component
// is open, and n + its component once that is closed: closed states then never lower a low link
// (every open discovery number is below n), and no separate on-stack flag is needed.
template <class Scalar>
void tarjan(const CsrView<Scalar>& Q, SccResult& out, SccWorkspace& ws) {
  const int n = Q.n;
  ws.index.assign(n, -1);
  ws.low.resize(n);
  ws.stack.clear();
  ws.calls.clear();
  out.states.resize(n);
  out.begin.clear();
  out.begin.reserve(static_cast<std::size_t>(n) + 1);  // one allocation, not a doubling per power of 2
  out.begin.push_back(0);
  int discovered = 0;
  int count = 0;
  std::int64_t listed = 0;  // states already written to out.states
  // Plain pointers in the loop over the edges (the vectors' sizes do not change below), and v's low
  // link in a register while its row is read.
  const std::int64_t* row_begin = Q.row_begin;
  const int* col = Q.col;
  const Scalar* val = Q.val;
  int* index = ws.index.data();
  int* low = ws.low.data();

  const auto discover = [&](int v) {
    index[v] = low[v] = discovered++;
    ws.stack.push_back(v);
    ws.calls.emplace_back(v, row_begin[v]);
  };
  for (int root = 0; root < n; ++root) {
    if (index[root] != -1) continue;
    discover(root);
    while (!ws.calls.empty()) {
      const int v = ws.calls.back().first;
      std::int64_t e = ws.calls.back().second;
      const std::int64_t end = row_begin[v + 1];
      int descend = -1;
      int low_v = low[v];
      for (; e < end; ++e) {
        const int w = col[e];
        if (w == v || is_zero(val[e])) continue;
        const int iw = index[w];
        if (iw == -1) {
          descend = w;
          ++e;
          break;
        }
        low_v = std::min(low_v, iw);  // w open (a closed one has iw >= n > every low link)
      }
      low[v] = low_v;
      if (descend >= 0) {
        ws.calls.back().second = e;
        discover(descend);  // may reallocate calls: nothing refers into it here
        continue;
      }
      ws.calls.pop_back();
      if (ws.low[v] == ws.index[v]) {  // v is the root of a component: it is everything above v
        const auto first = std::find(ws.stack.rbegin(), ws.stack.rend(), v).base() - 1;
        for (auto it = first; it != ws.stack.end(); ++it) {
          ws.index[*it] = n + count;
          out.states[listed++] = *it;
        }
        ws.stack.erase(first, ws.stack.end());
        std::sort(out.states.begin() + out.begin.back(), out.states.begin() + listed);
        out.begin.push_back(listed);
        ++count;
      }
      if (!ws.calls.empty()) {
        const int u = ws.calls.back().first;
        if (ws.low[v] < ws.low[u]) ws.low[u] = ws.low[v];
      }
    }
  }
  out.count = count;
  out.component.resize(n);
  for (int i = 0; i < n; ++i) out.component[i] = ws.index[i] - n;
}

// Whether the members (ascending) of component c are strongly connected by Q's edges among them: one
// depth-first search from the first with Tarjan's low links, which fails as soon as a second
// component closes. Local numbers come from the sorted members (no scratch of size n).
template <class Scalar>
bool strongly_connected(const CsrView<Scalar>& Q, const SccResult& scc, int c, SccWorkspace& ws) {
  const auto members = scc.members(c);
  const int m = static_cast<int>(members.size());
  ws.index.assign(m, -1);
  ws.low.resize(m);
  ws.calls.clear();
  int discovered = 0;
  const auto discover = [&](int v) {
    ws.index[v] = ws.low[v] = discovered++;
    ws.calls.emplace_back(v, Q.row_begin[members[v]]);
  };
  discover(0);
  while (!ws.calls.empty()) {
    const int v = ws.calls.back().first;
    const int i = members[v];
    std::int64_t e = ws.calls.back().second;
    int descend = -1;
    for (; e < Q.row_begin[i + 1]; ++e) {
      const int j = Q.col[e];
      if (j == i || is_zero(Q.val[e]) || scc.component[j] != c) continue;
      const int w = static_cast<int>(std::lower_bound(members.begin(), members.end(), j) - members.begin());
      if (ws.index[w] == -1) {
        descend = w;
        ++e;
        break;
      }
      ws.low[v] = std::min(ws.low[v], ws.index[w]);  // nothing has closed yet: every visited state is open
    }
    if (descend >= 0) {
      ws.calls.back().second = e;
      discover(descend);
      continue;
    }
    ws.calls.pop_back();
    if (ws.low[v] == ws.index[v] && v != 0) return false;  // a component of its own inside c
    if (!ws.calls.empty()) {
      const int u = ws.calls.back().first;
      ws.low[u] = std::min(ws.low[u], ws.low[v]);
    }
  }
  return discovered == m;
}
}  // namespace

int SccResult::largest() const {
  int best = 0;
  for (int c = 0; c < count; ++c) best = std::max(best, size(c));
  return best;
}

template <class Scalar>
void transient_components(const CsrView<Scalar>& Q, SccResult& out, SccWorkspace& workspace) {
  tarjan(Q, out, workspace);
}

template <class Scalar>
SccResult transient_components(const CsrMatrix<Scalar>& Q) {
  SccResult scc;
  SccWorkspace workspace;
  transient_components(view_of(Q), scc, workspace);
  return scc;
}

void solve_order_components(const CsrView<double>& Q, SccResult& out, SccWorkspace& workspace) {
  if (in_topological_order(Q)) number_in_reverse(Q.n, out);
  else tarjan(Q, out, workspace);
}

SccResult restrict_components(const SccResult& scc, const std::vector<char>& drop) {
  const auto n = scc.component.size();
  std::vector<int> index(n, -1);  // old state → new state
  int next = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!drop[static_cast<std::size_t>(scc.component[i])]) index[i] = next++;
  SccResult out;
  out.component.resize(static_cast<std::size_t>(next));
  out.states.resize(static_cast<std::size_t>(next));
  out.begin.assign(1, 0);
  std::int64_t at = 0;
  for (int c = 0; c < scc.count; ++c) {
    if (drop[static_cast<std::size_t>(c)]) continue;
    for (int i : scc.members(c)) {  // index is increasing, so members stay ascending
      out.component[static_cast<std::size_t>(index[static_cast<std::size_t>(i)])] = out.count;
      out.states[static_cast<std::size_t>(at++)] = index[static_cast<std::size_t>(i)];
    }
    out.begin.push_back(at);
    ++out.count;
  }
  return out;
}

std::optional<std::string> components_listing_misfit(int n, const SccResult& scc) {
  if (scc.component.size() != static_cast<std::size_t>(n) || scc.states.size() != static_cast<std::size_t>(n) ||
      scc.count < 0 || scc.begin.size() != static_cast<std::size_t>(scc.count) + 1 || scc.begin[0] != 0 ||
      scc.begin[scc.count] != n)
    return "the components given are of a system of another size";
  for (int c = 0; c < scc.count; ++c) {
    if (scc.begin[c + 1] <= scc.begin[c]) return "component " + std::to_string(c) + " is empty";
    int previous = -1;  // ascending members and n of them in all: every state listed exactly once
    for (int i : scc.members(c)) {
      if (i <= previous || i >= n || scc.component[i] != c)
        return "component " + std::to_string(c) + " lists a state that is not in it, or not in ascending order";
      previous = i;
    }
  }
  return std::nullopt;
}

template <class Scalar>
std::optional<std::string> components_connectivity_misfit(const CsrView<Scalar>& Q, const SccResult& scc) {
  SccWorkspace ws;  // sized by the largest component, not by n
  for (int c = 0; c < scc.count; ++c)
    if (scc.size(c) > 1 && !strongly_connected(Q, scc, c, ws))
      return "the components given do not fit Q: component " + std::to_string(c) + " (" +
             describe_component(scc, c) + ") is not strongly connected";
  return std::nullopt;
}

template <class Scalar>
std::optional<std::string> components_misfit(const CsrView<Scalar>& Q, const SccResult& scc) {
  const int n = Q.n;
  if (auto misfit = components_listing_misfit(n, scc)) return misfit;
  for (int i = 0; i < n; ++i) {
    const int ci = scc.component[i];
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e)
      if (scc.component[Q.col[e]] > ci && !is_zero(Q.val[e]))
        return "the components given do not fit Q: the edge " + std::to_string(i) + " -> " +
               std::to_string(Q.col[e]) + " goes to a later component";
  }
  return components_connectivity_misfit(Q, scc);
}

template <class Scalar>
int find_closed_component(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc,
                          int min_size) {
  for (int c = 0; c < scc.count; ++c) {
    if (scc.size(c) < min_size) continue;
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
template void transient_components(const CsrView<double>&, SccResult&, SccWorkspace&);
template void transient_components(const CsrView<mpq_class>&, SccResult&, SccWorkspace&);
template std::optional<std::string> components_misfit(const CsrView<double>&, const SccResult&);
template std::optional<std::string> components_misfit(const CsrView<mpq_class>&, const SccResult&);
template std::optional<std::string> components_connectivity_misfit(const CsrView<double>&, const SccResult&);
template std::optional<std::string> components_connectivity_misfit(const CsrView<mpq_class>&, const SccResult&);
template int find_closed_component(const CsrView<double>&, const std::vector<double>&, const SccResult&, int);
template int find_closed_component(const CsrView<mpq_class>&, const std::vector<mpq_class>&, const SccResult&, int);

}  // namespace mrsc::solver
