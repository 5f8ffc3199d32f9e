// Reach bounds of an interval Markov chain (ImcReach.hpp): greedy row optima rounded outward, the
// components successors first, closed forms checked against the fixpoint, iteration otherwise.
#include "mrsc/verifier/solver/ImcReach.hpp"

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/ImcGreedy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrsc::solver {
namespace {

struct Entry {
  double v, l, u;
  int self;  // 1 for the row's own state
};

using imc::add_down;
using imc::add_up;
using imc::down;
using imc::mul_down;
using imc::mul_up;
using imc::up;

// The row as (value, low, high), lows and highs clamped to [0, 1] (every true entry is a probability).
void row_entries(const IntervalChain& c, int i, const std::vector<double>& v, std::vector<Entry>& out) {
  out.clear();
  auto push = [&](double value, double lo, double hi, int self) {
    const double l = std::max(lo, 0.0), u = std::min(hi, 1.0);
    if (u <= 0.0) return;
    out.push_back(Entry{value, std::min(l, u), u, self});
  };
  for (std::int64_t e = c.begin[static_cast<std::size_t>(i)]; e < c.begin[static_cast<std::size_t>(i) + 1]; ++e) {
    const int j = c.to[static_cast<std::size_t>(e)];
    push(v[static_cast<std::size_t>(j)], c.lo[static_cast<std::size_t>(e)], c.hi[static_cast<std::size_t>(e)], j == i);
  }
  push(1.0, c.goal_lo[static_cast<std::size_t>(i)], c.goal_hi[static_cast<std::size_t>(i)], 0);
  push(0.0, c.rest_lo[static_cast<std::size_t>(i)], c.rest_hi[static_cast<std::size_t>(i)], 0);
}

// The greedy optimum of the row (ImcGreedy.hpp), within [0, 1] where every value is a probability.
double greedy_value(std::vector<Entry>& row, bool maximize) {
  const double value = imc::greedy_value(row, maximize);
  return maximize ? std::min(value, 1.0) : std::max(value, 0.0);
}

// The closed form of a single state with a self-loop, in plain doubles (a candidate, checked after):
// the optimal distribution is greedy for the order of the successors' values with the state's own
// value somewhere among them; for each place k the value is the ratio of the mass-weighted value
// leaving to the mass leaving, and the optimum is the best ratio over the places.
double closed_form_candidate(std::vector<Entry> row, bool maximize) {
  std::vector<Entry> others;
  Entry self{0.0, 0.0, 0.0, 1};
  for (const Entry& e : row) {
    if (e.self)
      self = e;
    else
      others.push_back(e);
  }
  imc::order(others, maximize);
  double best = maximize ? 0.0 : 1.0;
  bool any = false;
  std::vector<double> p(others.size());
  for (std::size_t k = 0; k <= others.size(); ++k) {
    double left = 1.0 - self.l;
    for (const Entry& e : others) left -= e.l;
    double ps = self.l;
    for (std::size_t j = 0; j < others.size(); ++j) p[j] = others[j].l;
    auto fill = [&](double& x, double room) {
      const double take = std::max(0.0, std::min(room, left));
      x += take;
      left -= take;
    };
    for (std::size_t j = 0; j <= others.size(); ++j) {
      if (j == k) fill(ps, self.u - self.l);
      if (j < others.size()) fill(p[j], others[j].u - others[j].l);
    }
    double num = 0.0, den = 0.0;
    for (std::size_t j = 0; j < others.size(); ++j) {
      num += p[j] * others[j].v;
      den += p[j];
    }
    if (!(den > 0.0)) {
      if (!maximize) return 0.0;  // the state can keep all its mass: the least value is 0
      continue;
    }
    const double r = std::min(1.0, num / den);
    best = !any ? r : maximize ? std::max(best, r) : std::min(best, r);
    any = true;
  }
  return any ? best : 0.0;
}

struct Side {
  bool maximize;
  std::vector<double>& val;
};

}  // namespace

double imc_row_value(const IntervalChain& chain, int i, const std::vector<double>& v, bool maximize) {
  std::vector<Entry> row;
  row_entries(chain, i, v, row);
  return greedy_value(row, maximize);
}

ImcBounds imc_reach_bounds(const IntervalChain& c, int max_sweeps) {
  const int n = c.n;
  ImcBounds out;
  out.low.assign(static_cast<std::size_t>(n), 0.0);
  out.high.assign(static_cast<std::size_t>(n), 1.0);
  if (n == 0) return out;

  // States that reach the goal along no entry that may be positive have value 0 in every chain.
  std::vector<std::vector<int>> pred(static_cast<std::size_t>(n));
  std::vector<char> can(static_cast<std::size_t>(n), 0);
  std::vector<int> work;
  for (int i = 0; i < n; ++i) {
    for (std::int64_t e = c.begin[static_cast<std::size_t>(i)]; e < c.begin[static_cast<std::size_t>(i) + 1]; ++e)
      if (c.hi[static_cast<std::size_t>(e)] > 0.0) pred[static_cast<std::size_t>(c.to[static_cast<std::size_t>(e)])].push_back(i);
    if (c.goal_hi[static_cast<std::size_t>(i)] > 0.0) {
      can[static_cast<std::size_t>(i)] = 1;
      work.push_back(i);
    }
  }
  while (!work.empty()) {
    const int j = work.back();
    work.pop_back();
    for (int i : pred[static_cast<std::size_t>(j)])
      if (!can[static_cast<std::size_t>(i)]) {
        can[static_cast<std::size_t>(i)] = 1;
        work.push_back(i);
      }
  }
  for (int i = 0; i < n; ++i)
    if (!can[static_cast<std::size_t>(i)]) out.high[static_cast<std::size_t>(i)] = 0.0;

  // Components successors first, over the entries that may be positive.
  std::vector<double> ones(c.hi.size());
  for (std::size_t e = 0; e < ones.size(); ++e) ones[e] = c.hi[e] > 0.0 ? 1.0 : 0.0;
  SccResult scc;
  SccWorkspace ws;
  transient_components(CsrView<double>(n, c.begin.data(), c.to.data(), ones.data()), scc, ws);
  out.components = scc.count;

  std::vector<Entry> row;
  Side sides[2] = {{false, out.low}, {true, out.high}};
  for (int comp = 0; comp < scc.count; ++comp) {
    const auto members = scc.members(comp);
    if (members.size() == 1 && !can[static_cast<std::size_t>(members[0])]) continue;  // 0 both sides
    if (members.size() == 1) {
      const int i = members[0];
      for (Side& side : sides) {
        std::vector<double>& val = side.val;
        double& x = val[static_cast<std::size_t>(i)];
        row_entries(c, i, val, row);
        const bool loop = std::any_of(row.begin(), row.end(), [](const Entry& e) { return e.self != 0; });
        if (!loop) {  // no self-loop: one greedy step is the answer
          x = greedy_value(row, side.maximize);
          ++out.verified_closed;
          continue;
        }
        const double candidate = closed_form_candidate(row, side.maximize);
        bool ok = false;
        if (!side.maximize) {
          // g(x) = F(x) - x is concave (F is a minimum of linear functions); with g(0) > 0 every x
          // with F(x) >= x lies below the least fixpoint, the least reach probability.
          x = 0.0;
          row_entries(c, i, val, row);
          if (greedy_value(row, false) <= 0.0) {
            ok = true;  // x = 0 is a sound lower bound
          } else {
            for (double delta : {0.0, 1e-15, 1e-13, 1e-11, 1e-9, 1e-7}) {
              x = std::max(0.0, down(candidate * (1.0 - delta)));
              row_entries(c, i, val, row);
              if (greedy_value(row, false) >= x) {
                ok = true;
                break;
              }
            }
          }
        } else {
          // Any x with F(x) <= x is above the least fixpoint (Knaster-Tarski).
          for (double delta : {0.0, 1e-15, 1e-13, 1e-11, 1e-9, 1e-7}) {
            x = std::min(1.0, up(candidate * (1.0 + delta) + delta * 1e-300));
            row_entries(c, i, val, row);
            if (greedy_value(row, true) <= x) {
              ok = true;
              break;
            }
          }
          if (!ok) x = 1.0;
        }
        if (ok) {
          ++out.verified_closed;
          continue;
        }
        // Monotone iteration from a sound start: from 0 for the min (stays below), from 1 for the max.
        ++out.iterated;
        x = side.maximize ? 1.0 : 0.0;
        bool done = false;
        for (int sweep = 0; sweep < max_sweeps && !done; ++sweep) {
          row_entries(c, i, val, row);
          const double next = greedy_value(row, side.maximize);
          done = side.maximize ? !(next < x) : !(next > x);
          x = side.maximize ? std::min(x, next) : std::max(x, next);
        }
        if (!done) out.converged = false;
      }
      continue;
    }
    // A larger component: Gauss-Seidel from below for the min and from above for the max. Each
    // sweep keeps low <= least value and high >= greatest value (monotone operator, sound starts).
    ++out.iterated;
    for (int i : members) {
      out.low[static_cast<std::size_t>(i)] = 0.0;
      if (can[static_cast<std::size_t>(i)]) out.high[static_cast<std::size_t>(i)] = 1.0;
    }
    bool converged = false;
    for (int sweep = 0; sweep < max_sweeps && !converged; ++sweep) {
      double moved = 0.0, width = 0.0;
      for (int i : members) {
        if (!can[static_cast<std::size_t>(i)]) continue;
        for (Side& side : sides) {
          double& x = side.val[static_cast<std::size_t>(i)];
          row_entries(c, i, side.val, row);
          const double next = greedy_value(row, side.maximize);
          const double nx = side.maximize ? std::min(x, next) : std::max(x, next);
          moved = std::max(moved, std::fabs(nx - x));
          x = nx;
        }
        width = std::max(width, out.high[static_cast<std::size_t>(i)] - out.low[static_cast<std::size_t>(i)]);
      }
      converged = width <= 1e-13;
      if (moved <= 1e-16) break;  // no progress left (an end component keeps the max from above)
    }
    if (!converged) out.converged = false;
  }
  return out;
}

}  // namespace mrsc::solver
