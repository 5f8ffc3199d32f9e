// The exact colouring of verifier/checks/Coloring.hpp: DSATUR branch and bound (Brélaz 1979), the
// greedy clique pre-coloured to break colour symmetry, with a node-counted clock check.
#include "mrsc/verifier/checks/Coloring.hpp"

#include <chrono>

namespace mrsc {

namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

// The colouring search state: colours, per-vertex counts of neighbour colours, saturation degrees.
class Dsatur {
public:
  Dsatur(const UndirectedGraph& g, int max_colors)
      : g_(g), color_(z(g.n), -1), count_(z(g.n), std::vector<int>(z(max_colors) + 1, 0)), sat_(z(g.n), 0) {}

  // The uncoloured vertex of highest saturation; ties: most uncoloured neighbours, then lowest index.
  int pick() const {
    int best = -1, best_sat = -1, best_deg = -1;
    for (int v = 0; v < g_.n; ++v) {
      if (color_[z(v)] >= 0) continue;
      int deg = 0;
      for (int w : g_.adjacency[z(v)]) deg += color_[z(w)] < 0 ? 1 : 0;
      if (sat_[z(v)] > best_sat || (sat_[z(v)] == best_sat && deg > best_deg)) {
        best = v;
        best_sat = sat_[z(v)];
        best_deg = deg;
      }
    }
    return best;
  }
  bool allowed(int v, int c) const { return count_[z(v)][z(c)] == 0; }
  void assign(int v, int c) {
    color_[z(v)] = c;
    for (int w : g_.adjacency[z(v)])
      if (count_[z(w)][z(c)]++ == 0) ++sat_[z(w)];
  }
  void unassign(int v) {
    int c = color_[z(v)];
    color_[z(v)] = -1;
    for (int w : g_.adjacency[z(v)])
      if (--count_[z(w)][z(c)] == 0) --sat_[z(w)];
  }
  const std::vector<int>& colors() const { return color_; }

private:
  const UndirectedGraph& g_;
  std::vector<int> color_;
  std::vector<std::vector<int>> count_;
  std::vector<int> sat_;
};

Coloring dsatur_greedy(const UndirectedGraph& g) {
  Dsatur d(g, g.n);
  for (int k = 0; k < g.n; ++k) {
    int v = d.pick();
    int c = 0;
    while (!d.allowed(v, c)) ++c;
    d.assign(v, c);
  }
  Coloring out;
  out.color = d.colors();
  canonicalize(out);
  return out;
}

class Search {
public:
  Search(const UndirectedGraph& g, Coloring& best, double limit)
      : g_(g), best_(best), d_(g, best.colors), limit_(limit), start_(std::chrono::steady_clock::now()) {}

  void run(const std::vector<int>& clique) {
    for (std::size_t i = 0; i < clique.size(); ++i) d_.assign(clique[i], static_cast<int>(i));
    dfs(static_cast<int>(clique.size()), static_cast<int>(clique.size()));
  }
  bool timed_out() const { return timed_out_; }
  long long nodes() const { return nodes_; }

private:
  // One level of the search per vertex: the vertex branched on, the colour it holds now (-1 before the
  // first), and the colours used and vertices coloured above it. An explicit stack, not recursion: a
  // graph of many thousand vertices must not exhaust the call stack.
  struct Frame {
    int v, c, used, colored;
  };

  // Starts the level below a node with `colored` vertices coloured using `used` colours; false when
  // that node is a leaf (all coloured, or the search is over).
  bool enter(std::vector<Frame>& stack, int colored, int used) {
    if (done_ || timed_out_) return false;
    if ((++nodes_ & 255) == 0) {
      std::chrono::duration<double> t = std::chrono::steady_clock::now() - start_;
      if (t.count() > limit_) {
        timed_out_ = true;
        return false;
      }
    }
    if (colored == g_.n) {
      best_.color = d_.colors();
      best_.colors = used;
      if (used <= best_.lower_bound) done_ = true;
      return false;
    }
    stack.push_back(Frame{d_.pick(), -1, used, colored});
    return true;
  }

  void dfs(int colored, int used) {
    std::vector<Frame> stack;
    enter(stack, colored, used);
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.c >= 0) {
        // Back from the branch that gave f.v colour f.c.
        d_.unassign(f.v);
        if (done_ || timed_out_ || f.used >= best_.colors) {  // over, or the best improved past this branch
          stack.pop_back();
          continue;
        }
      }
      // Colours 0..used-1, or one new colour while that still beats the best.
      const int top = f.used + 1 < best_.colors ? f.used : f.used - 1;
      int c = f.c + 1;
      while (c <= top && !d_.allowed(f.v, c)) ++c;
      if (c > top) {
        stack.pop_back();
        continue;
      }
      f.c = c;
      d_.assign(f.v, c);
      const int next_colored = f.colored + 1, next_used = c == f.used ? f.used + 1 : f.used;
      enter(stack, next_colored, next_used);  // may reallocate the stack: f is not used after this
    }
  }

  const UndirectedGraph& g_;
  Coloring& best_;
  Dsatur d_;
  double limit_;
  std::chrono::steady_clock::time_point start_;
  long long nodes_ = 0;
  bool done_ = false, timed_out_ = false;
};

}  // namespace

Coloring color_exact(const UndirectedGraph& g, double time_limit_seconds) {
  Coloring best = color_greedy(g);
  Coloring ds = dsatur_greedy(g);
  if (ds.colors < best.colors) best.color = ds.color, best.colors = ds.colors;
  const std::vector<int> clique = greedy_clique(g);
  best.lower_bound = static_cast<int>(clique.size());
  best.proved_optimal = best.colors <= best.lower_bound;
  best.timed_out = false;
  if (best.proved_optimal) return best;
  if (time_limit_seconds <= 0) {
    best.timed_out = true;
    return best;
  }
  Search s(g, best, time_limit_seconds);
  s.run(clique);
  best.nodes = s.nodes();
  best.timed_out = s.timed_out();
  best.proved_optimal = !best.timed_out || best.colors <= best.lower_bound;
  canonicalize(best);
  return best;
}

}  // namespace mrsc
