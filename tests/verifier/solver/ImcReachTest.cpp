// imc_reach_bounds and imc_rounds_bounds against brute force: on tiny random interval chains, every
// vertex of every row's polytope is enumerated, every deterministic vertex policy solved, min/max taken.
#include "mrsc/verifier/solver/ImcReach.hpp"
#include "mrsc/verifier/solver/ImcReward.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace mrsc::solver;

namespace {

// One row's successors: transient states 0..n-1, n = goal, n + 1 = rest.
struct Row {
  std::vector<int> to;
  std::vector<double> lo, hi;
};

// The vertices of {lo <= p <= hi, sum p = 1}: all coordinates but one at a bound, the free one
// taking the rest when it fits.
std::vector<std::vector<double>> vertices(const Row& r) {
  const std::size_t m = r.to.size();
  std::vector<std::vector<double>> out;
  for (std::size_t free = 0; free < m; ++free)
    for (std::uint32_t mask = 0; mask < (1u << m); ++mask) {
      if (mask >> free & 1u) continue;
      std::vector<double> p(m);
      double sum = 0;
      for (std::size_t j = 0; j < m; ++j)
        if (j != free) sum += p[j] = (mask >> j & 1u) ? r.hi[j] : r.lo[j];
      p[free] = 1 - sum;
      if (p[free] >= r.lo[free] - 1e-12 && p[free] <= r.hi[free] + 1e-12) out.push_back(p);
    }
  return out;
}

// P(reach goal) of one point chain: states that cannot reach the goal are 0; the rest leave their
// set with positive probability, so (I - P) restricted to them is nonsingular (Gaussian elimination).
std::vector<double> reach(int n, const std::vector<Row>& rows, const std::vector<std::vector<double>>& p) {
  std::vector<char> can(n, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (can[i]) continue;
      for (std::size_t k = 0; k < rows[i].to.size(); ++k) {
        const int j = rows[i].to[k];
        if (p[i][k] > 0 && (j == n || (j < n && can[j]))) can[i] = 1;
      }
      if (can[i]) changed = true;
    }
  }
  std::vector<std::vector<double>> A(n, std::vector<double>(n + 1, 0.0));
  for (int i = 0; i < n; ++i) {
    A[i][i] = 1;
    if (!can[i]) continue;
    for (std::size_t k = 0; k < rows[i].to.size(); ++k) {
      const int j = rows[i].to[k];
      if (j == n) A[i][n] += p[i][k];
      else if (j < n && can[j]) A[i][j] -= p[i][k];
    }
  }
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[piv][c])) piv = r;
    std::swap(A[c], A[piv]);
    for (int r = 0; r < n; ++r) {
      if (r == c || A[r][c] == 0) continue;
      const double f = A[r][c] / A[c][c];
      for (int k = c; k <= n; ++k) A[r][k] -= f * A[c][k];
    }
  }
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = A[i][n] / A[i][i];
  return x;
}

// E[steps until absorption] of one point chain: a state that can reach a state from which no
// absorbing state is reachable (along positive entries) is never absorbed with positive probability,
// so infinite; the others leave their set surely, and (I - Q) E = 1 over them is nonsingular.
std::vector<double> steps(int n, const std::vector<Row>& rows, const std::vector<std::vector<double>>& p) {
  auto closure = [&](std::vector<char> mark, bool forward) {  // states reaching a marked one
    for (bool changed = true; changed;) {
      changed = false;
      for (int i = 0; i < n; ++i) {
        if (mark[i]) continue;
        for (std::size_t k = 0; k < rows[i].to.size(); ++k) {
          const int j = rows[i].to[k];
          if (p[i][k] > 0 && (j < n ? mark[j] != 0 : forward)) mark[i] = 1;
        }
        if (mark[i]) changed = true;
      }
    }
    return mark;
  };
  const std::vector<char> absorbs = closure(std::vector<char>(n, 0), true);
  std::vector<char> hopeless(n);
  for (int i = 0; i < n; ++i) hopeless[i] = !absorbs[i];
  const std::vector<char> bad = closure(hopeless, false);
  std::vector<std::vector<double>> A(n, std::vector<double>(n + 1, 0.0));
  for (int i = 0; i < n; ++i) {
    A[i][i] = 1;
    if (bad[i]) continue;
    A[i][n] = 1;
    for (std::size_t k = 0; k < rows[i].to.size(); ++k) {
      const int j = rows[i].to[k];
      if (j < n) A[i][j] -= p[i][k];
    }
  }
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[piv][c])) piv = r;
    std::swap(A[c], A[piv]);
    for (int r = 0; r < n; ++r) {
      if (r == c || A[r][c] == 0) continue;
      const double f = A[r][c] / A[c][c];
      for (int k = c; k <= n; ++k) A[r][k] -= f * A[c][k];
    }
  }
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = bad[i] ? std::numeric_limits<double>::infinity() : A[i][n] / A[i][i];
  return x;
}

struct Case {
  int n;
  std::vector<Row> rows;
  bool leaves;  // every row has a positive low to an absorbing state (no end components)
};

Case random_case(std::mt19937& g) {
  std::uniform_int_distribution<int> size(1, 3);
  std::uniform_real_distribution<double> u(0, 1);
  Case c;
  c.n = size(g);
  c.leaves = true;
  for (int i = 0; i < c.n; ++i) {
    Row r;
    std::vector<int> all;
    for (int j = 0; j < c.n + 2; ++j) all.push_back(j);
    std::shuffle(all.begin(), all.end(), g);
    const int m = std::uniform_int_distribution<int>(1, std::min<int>(4, all.size()))(g);
    r.to.assign(all.begin(), all.begin() + m);
    std::vector<double> p(m);
    double sum = 0;
    for (double& x : p) sum += x = u(g) + 0.05;
    bool out = false;
    for (int k = 0; k < m; ++k) {
      p[k] /= sum;
      const double wide = u(g) < 0.3 ? 0.0 : 0.3 * u(g);
      r.lo.push_back(std::max(0.0, p[k] - wide * u(g)));
      r.hi.push_back(std::min(1.0, p[k] + wide * u(g)));
      if (u(g) < 0.1) r.lo.back() = 0;  // a probability that may vanish in the box
      if (r.to[k] >= c.n && r.lo.back() > 0) out = true;
    }
    c.leaves = c.leaves && out;
    c.rows.push_back(r);
  }
  return c;
}

IntervalChain to_chain(const Case& c) {
  IntervalChain ch;
  ch.n = c.n;
  ch.goal_lo.assign(c.n, 0);
  ch.goal_hi.assign(c.n, 0);
  ch.rest_lo.assign(c.n, 0);
  ch.rest_hi.assign(c.n, 0);
  for (int i = 0; i < c.n; ++i) {
    const Row& r = c.rows[i];
    for (std::size_t k = 0; k < r.to.size(); ++k) {
      if (r.to[k] == c.n) {
        ch.goal_lo[i] = r.lo[k];
        ch.goal_hi[i] = r.hi[k];
      } else if (r.to[k] == c.n + 1) {
        ch.rest_lo[i] = r.lo[k];
        ch.rest_hi[i] = r.hi[k];
      } else {
        ch.to.push_back(r.to[k]);
        ch.lo.push_back(r.lo[k]);
        ch.hi.push_back(r.hi[k]);
      }
    }
    ch.begin.push_back(static_cast<std::int64_t>(ch.to.size()));
  }
  return ch;
}

}  // namespace

// The brute force: min and max of solve(n, rows, policy) per state over every vertex policy (one
// vertex of each row's polytope per state), by enumerating them all like an odometer.
template <class Solve>
std::pair<std::vector<double>, std::vector<double>> vertex_extremes(const Case& c, Solve solve) {
  std::vector<std::vector<std::vector<double>>> verts;
  for (const Row& r : c.rows) verts.push_back(vertices(r));
  std::vector<double> lo(c.n, std::numeric_limits<double>::infinity()), hi(c.n, -1.0);
  std::vector<std::size_t> pick(c.n, 0);
  for (;;) {
    std::vector<std::vector<double>> p;
    for (int i = 0; i < c.n; ++i) p.push_back(verts[i][pick[i]]);
    const auto x = solve(c.n, c.rows, p);
    for (int i = 0; i < c.n; ++i) {
      lo[i] = std::min(lo[i], x[i]);
      hi[i] = std::max(hi[i], x[i]);
    }
    int k = 0;
    while (k < c.n && ++pick[k] == verts[k].size()) pick[k++] = 0;
    if (k == c.n) break;
  }
  return {lo, hi};
}

TEST_CASE("imc_reach_bounds equals min and max over every vertex policy", "[imc]") {
  std::mt19937 g(20260105);
  int tight = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Case c = random_case(g);
    const auto [lo, hi] = vertex_extremes(c, reach);
    const ImcBounds b = imc_reach_bounds(to_chain(c));
    INFO("trial " << trial << " states " << c.n);
    for (int i = 0; i < c.n; ++i) {
      CHECK(b.low[i] <= lo[i] + 1e-12);   // sound
      CHECK(b.high[i] >= hi[i] - 1e-12);
      CHECK(b.low[i] >= lo[i] - 1e-9);    // and tight: the min is attained in the IMC
      if (c.leaves) {
        CHECK(b.high[i] <= hi[i] + 1e-9);  // the max too when no end component keeps it from above
        ++tight;
      }
    }
  }
  CHECK(tight > 100);
}

TEST_CASE("imc_row_value rounds outward around the greedy optimum", "[imc]") {
  IntervalChain ch;
  ch.n = 2;
  ch.to = {1};
  ch.lo = {0.1};
  ch.hi = {0.5};
  ch.begin = {0, 1, 1};
  ch.goal_lo = {0.2, 1};
  ch.goal_hi = {0.6, 1};
  ch.rest_lo = {0.1, 0};
  ch.rest_hi = {0.7, 0};
  const std::vector<double> v = {0.0, 0.5};
  // min: lows 0.1*0.5 + 0.2 + 0, the remaining 0.6 to the rest (room 0.6): 0.25; max: 0.1*0.5+0.2,
  // remaining 0.6 to the goal up to 0.4 more, then 0.2 to state 1: 0.05+0.6+0.1 = 0.75.
  const double mn = imc_row_value(ch, 0, v, false), mx = imc_row_value(ch, 0, v, true);
  CHECK(mn <= 0.25);
  CHECK(mn > 0.25 - 1e-15);
  CHECK(mx >= 0.75);
  CHECK(mx < 0.75 + 1e-15);
}

TEST_CASE("imc_rounds_bounds equals min and max of E[steps] over every vertex policy", "[imc]") {
  std::mt19937 g(20260106);
  int finite_max = 0, infinite_max = 0, infinite_min = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Case c = random_case(g);
    const auto [lo, hi] = vertex_extremes(c, steps);
    const ImcRoundsBounds b = imc_rounds_bounds(to_chain(c));
    INFO("trial " << trial << " states " << c.n);
    for (int i = 0; i < c.n; ++i) {
      INFO("state " << i << ": brute force [" << lo[i] << ", " << hi[i] << "], bounds [" << b.low[i] << ", " << b.high[i] << "]");
      // Sound.
      CHECK(b.low[i] <= lo[i] * (1 + 1e-12));
      CHECK(b.high[i] >= hi[i] * (1 - 1e-12));
      // And tight: the min and max are attained in the IMC; an infinite one is found as such.
      if (std::isinf(lo[i])) {
        CHECK(std::isinf(b.low[i]));
        ++infinite_min;
      } else {
        CHECK(b.low[i] >= lo[i] * (1 - 1e-9));
      }
      if (std::isinf(hi[i])) {
        ++infinite_max;
      } else {
        CHECK(b.high[i] <= hi[i] * (1 + 1e-9));
        ++finite_max;
      }
    }
  }
  CHECK(finite_max > 100);
  CHECK(infinite_max > 10);
  CHECK(infinite_min > 5);
}

TEST_CASE("imc_rounds_bounds solves a slow self-loop in closed form and rounds its row outward", "[imc]") {
  // One state that stays with probability in [1 - 2e-9, 1 - 1e-9] and else succeeds: E in [5e8, 1e9].
  // Tight to 1e-5 relative: the row's remaining mass 1 - sum(lows) cancels to about 1e-7 relative of
  // the exit, and the checks move the candidates by up to a few times that.
  IntervalChain ch;
  ch.n = 1;
  ch.to = {0};
  ch.lo = {1 - 2e-9};
  ch.hi = {1 - 1e-9};
  ch.begin = {0, 1};
  ch.goal_lo = {1e-9};
  ch.goal_hi = {2e-9};
  ch.rest_lo = {0};
  ch.rest_hi = {0};
  const ImcRoundsBounds b = imc_rounds_bounds(ch);
  CHECK(b.low[0] <= 5e8);
  CHECK(b.low[0] >= 5e8 * (1 - 1e-5));
  CHECK(b.high[0] >= 1e9);
  CHECK(b.high[0] <= 1e9 * (1 + 1e-5));
  CHECK(b.converged);
  // The row operator at v: 1 + the least resp. greatest p v, rounded outward.
  const std::vector<double> v = {10.0};
  const double mn = imc_rounds_row_value(ch, 0, v, false), mx = imc_rounds_row_value(ch, 0, v, true);
  CHECK(mn <= 1 + 10 * (1 - 2e-9));
  CHECK(mn > 1 + 10 * (1 - 2e-9) - 1e-12);
  CHECK(mx >= 1 + 10 * (1 - 1e-9));
  CHECK(mx < 1 + 10 * (1 - 1e-9) + 1e-12);
  // A self-loop that may hold all the mass is an end component: no finite upper bound.
  ch.hi = {1.0};
  ch.goal_lo = {0.0};
  const ImcRoundsBounds e = imc_rounds_bounds(ch);
  CHECK(std::isinf(e.high[0]));
  CHECK(e.low[0] <= 5e8);
  CHECK(e.low[0] >= 5e8 * (1 - 1e-5));
}
