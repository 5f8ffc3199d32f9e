// Finds the closed classes of the chain with the solver layer's SCC routine (Tarjan on the chain's
// own arrays, not a copy), keeps those components for the solves, and gathers Q (a view of the chain's
// arrays when nothing is removed) and exit over the other transient states; exit is summed from
// non-negative parts.
#include "mrsc/verifier/analysis/TransientSystem.hpp"

#include "mrsc/verifier/solver/Components.hpp"

#include <type_traits>
#include <utility>

namespace mrsc {

template <class Scalar>
int TransientSystem<Scalar>::trapped_states() const {
  int n = 0;
  for (const auto& c : closed_classes) n += static_cast<int>(c.size());
  return n;
}

template <class Scalar>
TransientSystem<Scalar> transient_system(const AbsorbingChain<Scalar>& chain) {
  const int n = chain.size();
  const auto& T = chain.transitions;
  const solver::CsrView<Scalar> full{n, T.begin.data(), T.index.data(), T.value.data()};
  solver::SccResult scc;
  solver::SccWorkspace workspace;
  solver::transient_components(full, scc, workspace);

  TransientSystem<Scalar> sys;
  std::vector<char> closed_comp(static_cast<std::size_t>(scc.count), 0);
  for (int c = 0; c < scc.count; ++c) {
    bool closed = true;
    for (int i : scc.members(c)) {
      if (is_positive(chain.to_success[static_cast<std::size_t>(i)]) || is_positive(chain.to_failure[static_cast<std::size_t>(i)])) closed = false;
      for (std::int64_t k = T.begin[static_cast<std::size_t>(i)]; closed && k < T.begin[static_cast<std::size_t>(i) + 1]; ++k)
        if (scc.component[static_cast<std::size_t>(T.index[static_cast<std::size_t>(k)])] != c) closed = false;
      if (!closed) break;
    }
    if (closed) {
      closed_comp[static_cast<std::size_t>(c)] = 1;
      auto m = scc.members(c);
      sys.closed_classes.emplace_back(m.begin(), m.end());
    }
  }

  // can_end: components are numbered successors first, so one pass in increasing order sees every
  // successor component before its predecessors.
  std::vector<char> comp_can_end(static_cast<std::size_t>(scc.count), 0);
  for (int c = 0; c < scc.count; ++c) {
    char ok = 0;
    for (int i : scc.members(c)) {
      if (is_positive(chain.to_success[static_cast<std::size_t>(i)]) || is_positive(chain.to_failure[static_cast<std::size_t>(i)])) ok = 1;
      for (std::int64_t k = T.begin[static_cast<std::size_t>(i)]; !ok && k < T.begin[static_cast<std::size_t>(i) + 1]; ++k) {
        int d = scc.component[static_cast<std::size_t>(T.index[static_cast<std::size_t>(k)])];
        if (d != c && comp_can_end[static_cast<std::size_t>(d)]) ok = 1;
      }
      if (ok) break;
    }
    comp_can_end[static_cast<std::size_t>(c)] = ok;
  }
  sys.can_end.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) sys.can_end[static_cast<std::size_t>(i)] = comp_can_end[static_cast<std::size_t>(scc.component[static_cast<std::size_t>(i)])];

  sys.block_of.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (!closed_comp[static_cast<std::size_t>(scc.component[static_cast<std::size_t>(i)])]) {
      sys.block_of[static_cast<std::size_t>(i)] = sys.size();
      sys.chain_of.push_back(i);
    }
  sys.exit.reserve(static_cast<std::size_t>(sys.size()));
  sys.to_trapped.reserve(static_cast<std::size_t>(sys.size()));
  const bool whole_chain = std::is_same_v<Scalar, double> && sys.size() == n;
  solver::CsrMatrix<Scalar>& Q = sys.own;
  if (!whole_chain) {
    Q.n = sys.size();
    // Sized once: grown by doubling, the copy would hold up to twice its size at the peak of the
    // analysis (the chain's transitions are an upper bound).
    Q.row_begin.reserve(static_cast<std::size_t>(sys.size()) + 1);
    Q.col.reserve(T.index.size());
    Q.val.reserve(T.value.size());
    Q.row_begin.push_back(0);
  }
  // The whole chain (no closed class, doubles): nothing is trapped (x + 0 is x) and nothing copied,
  // so the pass over the transitions is skipped.
  for (int i : sys.chain_of) {
    Scalar trapped(0);
    for (std::int64_t k = T.begin[static_cast<std::size_t>(i)]; !whole_chain && k < T.begin[static_cast<std::size_t>(i) + 1]; ++k) {
      int j = sys.block_of[static_cast<std::size_t>(T.index[static_cast<std::size_t>(k)])];
      if (j < 0) {
        trapped += T.value[static_cast<std::size_t>(k)];
      } else if (!whole_chain) {
        Q.col.push_back(j);
        Q.val.push_back(T.value[static_cast<std::size_t>(k)]);
      }
    }
    if (!whole_chain) Q.row_begin.push_back(static_cast<std::int64_t>(Q.col.size()));
    Scalar e = chain.exit(i);
    e += trapped;
    sys.exit.push_back(e);
    sys.to_trapped.push_back(trapped);
  }
  // Without closed classes every state is in the block, numbered as in the chain (block_of[i] = i):
  // the block's Q is the chain's transitions themselves.
  sys.Q = whole_chain ? full : solver::CsrView<Scalar>(Q);
  // Removing the closed classes (whole components) leaves the others intact and in order; with none
  // to remove, the restriction would be a copy of scc (fresh pages), so scc itself is kept.
  if (sys.closed_classes.empty()) sys.components = std::move(scc);
  else sys.components = solver::restrict_components(scc, closed_comp);
  return sys;
}

template struct TransientSystem<double>;
template struct TransientSystem<mpq_class>;
template TransientSystem<double> transient_system<double>(const AbsorbingChain<double>&);
template TransientSystem<mpq_class> transient_system<mpq_class>(const AbsorbingChain<mpq_class>&);

}  // namespace mrsc
