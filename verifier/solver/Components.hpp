// Strongly connected components of the transient graph in the order the topological solvers need (one
// iterative pass of Tarjan's algorithm on the CSR matrix, O(n + nnz)), and the exact closed-class test.
#pragma once

#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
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

// The scratch of the search (O(n)), kept by a caller that decomposes many matrices: touching fresh
// pages costs more here than the search itself.
struct SccWorkspace {
  std::vector<int> index;                           // discovery number, or n + component when done
  std::vector<int> low;                             // Tarjan's low link
  std::vector<int> stack;                           // states whose component is still open
  std::vector<std::pair<int, std::int64_t>> calls;  // the depth-first path: state, next entry to look at
};

// The components of the graph with an edge i → j for every entry Q_ij ≠ 0, i ≠ j (self-loops do not
// matter for the components). They are numbered successors first: for every edge from component a to
// a different component b, b < a; so 0, 1, 2, ... is a reverse topological order of the condensation.
//
// Tarjan's algorithm (R. Tarjan, "Depth-first search and linear graph algorithms", SIAM J. Comput.
// 1(2), 1972) directly on the CSR arrays, with the depth-first path on an explicit stack instead of
// recursion (chains have millions of states): a component is numbered when its root finishes, and
// every component reachable from it has finished before, which is the successors-first numbering.
// Roots and edges are taken in index order, as boost::strong_components takes them, so the numbering
// is the one it gives (the tests compare the two on random graphs): closed classes, listed by
// component, keep the order they were reported in before. The second form writes into the caller's
// storage and reads a matrix it does not own (the chain's transitions).
template <class Scalar>
SccResult transient_components(const CsrMatrix<Scalar>& Q);
template <class Scalar>
void transient_components(const CsrView<Scalar>& Q, SccResult& out, SccWorkspace& workspace);

// The components a solve uses, where any successors-first numbering serves: when every edge already
// goes from a state to a later one (a chain built breadth first along a task DAG often does), each
// state is its own component, numbered n−1−i, and one look at the columns finds that without a
// search; otherwise transient_components.
void solve_order_components(const CsrView<double>& Q, SccResult& out, SccWorkspace& workspace);

// The components of the matrix that consists of the states of the components c of scc with
// drop[c] == 0 (renumbered 0, 1, ... in increasing order, as a sub-block is taken). Removing whole
// components neither splits nor joins the others (a path between two states of one component never
// leaves it), so these are that matrix's components, in scc's order. O(n).
SccResult restrict_components(const SccResult& scc, const std::vector<char>& drop);

// nullopt when scc are exactly the components of Q in a successors-first numbering, else what is
// wrong: sizes, every state listed once under its own component (ascending), every edge going to
// its own or a smaller component (so each listed component is a union of true ones), and each
// listed component of two or more states strongly connected (so it is one), by a search inside it.
// Exact, O(n + nnz); for a task DAG, where every component is one state, one look at every entry.
// Q must be well formed (find_input_problem, SystemChecks.hpp).
template <class Scalar>
std::optional<std::string> components_misfit(const CsrView<Scalar>& Q, const SccResult& scc);
template <class Scalar>
std::optional<std::string> components_misfit(const CsrMatrix<Scalar>& Q, const SccResult& scc) {
  return components_misfit(CsrView<Scalar>(Q), scc);
}
// The parts of components_misfit, for a caller that checks the edges in a pass of its own
// (SolveSteps.cpp fuses that pass with the input check): the sizes and the listing (O(n), Q not
// read), and the search inside every component of two or more states. components_misfit is the
// listing, then the edges, then the search, each returning the first problem it finds.
std::optional<std::string> components_listing_misfit(int n, const SccResult& scc);
template <class Scalar>
std::optional<std::string> components_connectivity_misfit(const CsrView<Scalar>& Q, const SccResult& scc);

// The first closed component, or -1 when there is none. A component is closed when no probability
// ever leaves it: every member has exit 0 and every transition of every member stays inside. Its rows
// of A = I − Q then sum to 0, so A is singular. Conversely, without a closed component every diagonal
// block A_CC is irreducible and diagonally dominant (row surplus exit_i + Σ_{j∉C} Q_ij ≥ 0), strictly
// in at least one row, hence nonsingular (Taussky's theorem), and so is the block-triangular A. The
// test is exact: it compares entries with zero, nothing else. With min_size > 1 only the components of
// at least min_size states are tested (for a caller that tested the single states itself).
template <class Scalar>
int find_closed_component(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc,
                          int min_size = 1);
template <class Scalar>
int find_closed_component(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit, const SccResult& scc) {
  return find_closed_component(CsrView<Scalar>(Q), exit, scc);
}

// "transient states {3, 4, 9} (3 states)", listing at most the first 10 states.
std::string describe_component(const SccResult& scc, int c);

}  // namespace mrsc::solver
