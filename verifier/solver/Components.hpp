// Strongly connected components of the transient graph in the order the topological solvers need (Tarjan
// via boost::strong_components, O(n + nnz)), and the exact test for a singular I − Q (a closed class).
#pragma once

#include "verifier/solver/SparseSystem.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mrsc::solver {

struct SccResult {
  int count = 0;                    // number of components
  std::vector<int> component;       // component[i]: the component of state i, in [0, count)
  std::vector<std::int64_t> begin;  // count + 1 offsets into states
  std::vector<int> states;          // component c is states[begin[c] .. begin[c+1]), ascending

  std::span<const int> members(int c) const {
    return {states.data() + begin[c], static_cast<std::size_t>(begin[c + 1] - begin[c])};
  }
  int size(int c) const { return static_cast<int>(begin[c + 1] - begin[c]); }
  int largest() const;  // the size of the largest component (0 when there is none)
};

// The components of the graph with an edge i → j for every entry Q_ij ≠ 0, i ≠ j (self-loops do not
// matter for the components). They are numbered successors first: for every edge from component a to
// a different component b, b < a; so 0, 1, 2, ... is a reverse topological order of the condensation.
// This is the numbering boost::strong_components produces (Tarjan numbers a component when its root
// finishes, and every component reachable from it has finished before); it is verified on every call
// (O(nnz)) and a violation throws std::logic_error.
template <class Scalar>
SccResult transient_components(const CsrMatrix<Scalar>& Q);

// The first closed component, or -1 when there is none. A component is closed when no probability
// ever leaves it: every member has exit 0 and every transition of every member stays inside. Its rows
// of A = I − Q then sum to 0, so A is singular. Conversely, without a closed component every diagonal
// block A_CC is irreducible and diagonally dominant (row surplus exit_i + Σ_{j∉C} Q_ij ≥ 0), strictly
// in at least one row, hence nonsingular (Taussky's theorem), and so is the block-triangular A. The
// test is exact: it compares entries with zero, nothing else.
template <class Scalar>
int find_closed_component(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc);

// "transient states {3, 4, 9} (3 states)", listing at most the first 10 states.
std::string describe_component(const SccResult& scc, int c);

}  // namespace mrsc::solver
