// E[rounds] bounds of an interval Markov chain (ImcReward.hpp): end components by graph search, the
// components successors first, candidates by policy iteration or Gauss-Seidel, checked fixpoints.
#include "mrsc/verifier/solver/ImcReward.hpp"

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/ImcGreedy.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrsc::solver {
namespace {

// How far a candidate is moved (relatively) before its check: moving x by d gains an absolute margin
// of about d in the check, which must beat the rounding, about 1e-16 x per term and the cancellation in
// the row's remaining mass 1 - sum(lows); so a large E (a slow self-loop) needs a larger d.
constexpr double kDeltas[] = {0.0, 1e-15, 1e-13, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};

struct Entry {
  double v, l, u;
  int to;  // the transient successor, or -1 for the goal and the rest (value 0)
};

using imc::add_down;
using imc::add_up;
using imc::down;
using imc::kInf;
using imc::mul_down;
using imc::mul_up;
using imc::order;
using imc::up;

void row_entries(const IntervalChain& c, int i, const std::vector<double>& v, std::vector<Entry>& out) {
  out.clear();
  auto push = [&](double value, double lo, double hi, int to) {
    const double l = std::max(lo, 0.0), u = std::min(hi, 1.0);
    if (u <= 0.0) return;
    out.push_back(Entry{value, std::min(l, u), u, to});
  };
  const auto s = static_cast<std::size_t>(i);
  for (std::int64_t e = c.begin[s]; e < c.begin[s + 1]; ++e) {
    const int j = c.to[static_cast<std::size_t>(e)];
    push(v[static_cast<std::size_t>(j)], c.lo[static_cast<std::size_t>(e)], c.hi[static_cast<std::size_t>(e)], j);
  }
  push(0.0, c.goal_lo[s], c.goal_hi[s], -1);
  push(0.0, c.rest_lo[s], c.rest_hi[s], -1);
}

// The greedy optimum of the row (ImcGreedy.hpp; values >= 0, +inf allowed).
double greedy_value(std::vector<Entry>& row, bool maximize) { return imc::greedy_value(row, maximize); }

// The same greedy distribution in plain doubles (a policy for the candidate's linear solve), aligned
// with the row as ordered.
std::vector<double> greedy_policy(std::vector<Entry>& row, bool maximize) {
  order(row, maximize);
  std::vector<double> p(row.size());
  double left = 1.0;
  for (std::size_t k = 0; k < row.size(); ++k) left -= p[k] = row[k].l;
  for (std::size_t k = 0; k < row.size() && left > 0.0; ++k) {
    const double take = std::min(row[k].u - row[k].l, left);
    if (take <= 0.0) continue;
    p[k] += take;
    left -= take;
  }
  return p;
}

}  // namespace

double imc_rounds_row_value(const IntervalChain& chain, int i, const std::vector<double>& v, bool maximize) {
  std::vector<Entry> row;
  row_entries(chain, i, v, row);
  const double g = greedy_value(row, maximize);
  return maximize ? add_up(1.0, g) : add_down(1.0, g);
}

ImcRoundsBounds imc_rounds_bounds(const IntervalChain& c, int max_sweeps) {
  const int n = c.n;
  const auto N = static_cast<std::size_t>(n);
  ImcRoundsBounds out;
  out.low.assign(N, 0.0);
  out.high.assign(N, 0.0);
  if (n == 0) return out;

  // Infinite for every chain: the greatest probability of absorption (the goal and the rest merged,
  // a relaxation, so its upper bound is still an upper bound) is below 1.
  IntervalChain merged = c;
  for (std::size_t i = 0; i < N; ++i) {
    merged.goal_lo[i] = add_down(std::max(c.goal_lo[i], 0.0), std::max(c.rest_lo[i], 0.0));
    merged.goal_hi[i] = add_up(std::max(c.goal_hi[i], 0.0), std::max(c.rest_hi[i], 0.0));
    merged.rest_lo[i] = merged.rest_hi[i] = 0.0;
  }
  const ImcBounds absorb = imc_reach_bounds(merged, max_sweeps);
  std::vector<char> never(N, 0);  // E = inf in every chain
  for (std::size_t i = 0; i < N; ++i) never[i] = absorb.high[i] < 1.0;

  // End components (states whose rows can all keep their mass in a strongly connected set): the
  // usual maximal end component search, removing states that cannot stay in their component of the
  // rest until none is removed. Generous where it rounds (the room summed up), so that no end
  // component is missed; a state that can reach one may never be absorbed: E_max = inf.
  std::vector<char> in(N, 1);
  std::vector<double> keep(c.hi.size());
  SccResult scc;
  SccWorkspace ws;
  for (bool removed = true; removed;) {
    removed = false;
    for (std::size_t i = 0; i < N; ++i)
      for (std::int64_t e = c.begin[i]; e < c.begin[i + 1]; ++e) {
        const auto j = static_cast<std::size_t>(c.to[static_cast<std::size_t>(e)]);
        keep[static_cast<std::size_t>(e)] = in[i] && in[j] && c.hi[static_cast<std::size_t>(e)] > 0.0 ? 1.0 : 0.0;
      }
    transient_components(CsrView<double>(n, c.begin.data(), c.to.data(), keep.data()), scc, ws);
    std::vector<std::size_t> drop;
    for (std::size_t i = 0; i < N; ++i) {
      if (!in[i]) continue;
      bool stays = !(c.goal_lo[i] > 0.0) && !(c.rest_lo[i] > 0.0);
      double room = 0.0;
      for (std::int64_t e = c.begin[i]; e < c.begin[i + 1] && stays; ++e) {
        const auto j = static_cast<std::size_t>(c.to[static_cast<std::size_t>(e)]);
        const bool inside = in[j] && scc.component[j] == scc.component[i];
        if (!inside && c.lo[static_cast<std::size_t>(e)] > 0.0) stays = false;
        if (inside && c.hi[static_cast<std::size_t>(e)] > 0.0) room = add_up(room, std::min(c.hi[static_cast<std::size_t>(e)], 1.0));
      }
      if (!stays || room < 1.0) drop.push_back(i);
    }
    for (std::size_t i : drop) in[i] = 0;
    removed = !drop.empty();
  }
  std::vector<std::vector<int>> pred(N);
  for (std::size_t i = 0; i < N; ++i)
    for (std::int64_t e = c.begin[i]; e < c.begin[i + 1]; ++e)
      if (c.hi[static_cast<std::size_t>(e)] > 0.0) pred[static_cast<std::size_t>(c.to[static_cast<std::size_t>(e)])].push_back(static_cast<int>(i));
  std::vector<char> may_stay(N, 0);  // may reach an end component: E_max = inf
  std::vector<int> work;
  for (std::size_t i = 0; i < N; ++i)
    if (in[i]) {
      may_stay[i] = 1;
      work.push_back(static_cast<int>(i));
    }
  while (!work.empty()) {
    const int j = work.back();
    work.pop_back();
    for (int i : pred[static_cast<std::size_t>(j)])
      if (!may_stay[static_cast<std::size_t>(i)]) {
        may_stay[static_cast<std::size_t>(i)] = 1;
        work.push_back(i);
      }
  }

  // Components successors first, over the entries that may be positive.
  std::vector<double> ones(c.hi.size());
  for (std::size_t e = 0; e < ones.size(); ++e) ones[e] = c.hi[e] > 0.0 ? 1.0 : 0.0;
  transient_components(CsrView<double>(n, c.begin.data(), c.to.data(), ones.data()), scc, ws);
  out.components = scc.count;

  std::vector<Entry> row;
  auto F = [&](int i, const std::vector<double>& val, bool maximize) {
    row_entries(c, i, val, row);
    const double g = greedy_value(row, maximize);
    return maximize ? add_up(1.0, g) : add_down(1.0, g);
  };
  // Gauss-Seidel sweeps of the rounded operator over `free` from the values in val, until a sweep
  // moves no value by more than 1e-15 relative; returns whether it got there. From 0 on the min side
  // every sweep stays below the least fixpoint (monotone operator rounded down).
  auto sweeps = [&](const std::vector<int>& free, std::vector<double>& val, bool maximize, int limit) {
    for (int sweep = 0; sweep < limit; ++sweep) {
      bool still = false;
      for (int i : free) {
        double& x = val[static_cast<std::size_t>(i)];
        const double next = std::max(x, F(i, val, maximize));
        if (std::isinf(next) || next - x > 1e-15 * std::max(1.0, next)) still = true;
        x = next;
      }
      if (!still) return true;
    }
    return false;
  };
  // Policy iteration on a small component: the greedy row at the current values fixed, the linear
  // system (I - P) y = 1 + P_out v_out solved densely (the diagonal as the sum of the row's other
  // entries, as Analysis.cpp forms it), repeated until the values stop moving. A candidate only.
  auto policy_iteration = [&](const std::vector<int>& free, std::vector<double>& val, bool maximize) {
    const int m = static_cast<int>(free.size());
    std::vector<int> local(N, -1);
    for (int k = 0; k < m; ++k) local[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])] = k;
    for (int round = 0; round < 60; ++round) {
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
      Eigen::VectorXd b = Eigen::VectorXd::Ones(m);
      for (int k = 0; k < m; ++k) {
        const int i = free[static_cast<std::size_t>(k)];
        row_entries(c, i, val, row);
        const std::vector<double> p = greedy_policy(row, maximize);
        for (std::size_t e = 0; e < row.size(); ++e) {
          if (row[e].to == i || p[e] == 0.0) continue;
          A(k, k) += p[e];
          if (row[e].to < 0) continue;
          const int j = local[static_cast<std::size_t>(row[e].to)];
          if (j >= 0)
            A(k, j) -= p[e];
          else
            b(k) += p[e] * row[e].v;
        }
      }
      if (!b.allFinite()) return;
      const Eigen::VectorXd y = A.partialPivLu().solve(b);
      if (!y.allFinite() || y.minCoeff() < 0.0) return;
      double moved = 0.0;
      for (int k = 0; k < m; ++k) {
        double& x = val[static_cast<std::size_t>(free[static_cast<std::size_t>(k)])];
        moved = std::max(moved, std::fabs(y(k) - x) / std::max(1.0, y(k)));
        x = y(k);
      }
      if (moved <= 1e-15) return;
    }
  };

  for (int comp = 0; comp < scc.count; ++comp) {
    const auto members = scc.members(comp);
    for (bool maximize : {false, true}) {
      std::vector<double>& val = maximize ? out.high : out.low;
      std::vector<int> free;
      for (int i : members) {
        const bool infinite = maximize ? may_stay[static_cast<std::size_t>(i)] : never[static_cast<std::size_t>(i)];
        val[static_cast<std::size_t>(i)] = infinite ? kInf : 0.0;
        if (!infinite) free.push_back(i);
      }
      if (maximize) {
        // In a strongly connected component every member reaches every other and every successor
        // along possibly-positive entries: one infinite value makes them all infinite.
        bool unbounded = free.size() < members.size();
        for (int i : members) {
          if (unbounded) break;
          row_entries(c, i, val, row);
          for (const Entry& e : row) unbounded = unbounded || std::isinf(e.v);
        }
        if (unbounded) {
          for (int i : members) val[static_cast<std::size_t>(i)] = kInf;
          ++out.unbounded;
          continue;
        }
      }
      if (free.empty()) continue;
      const bool small = free.size() <= 64;
      bool met = sweeps(free, val, maximize, small ? 8 : max_sweeps);
      if (!maximize && (met || !small)) {  // the iteration from 0 is the bound
        ++out.iterated;
        if (!met) out.converged = false;
        continue;
      }
      std::vector<double> from_below;  // the min side's sound iterate, kept in case the check fails
      for (int i : free) from_below.push_back(val[static_cast<std::size_t>(i)]);
      if (small) policy_iteration(free, val, maximize);
      std::vector<double> candidate;
      for (int i : free) candidate.push_back(val[static_cast<std::size_t>(i)]);
      bool certified = false;
      if (!maximize) {
        // x with F_min(x) >= x (rounded down) is below the least fixpoint: with cost 1 per step every
        // finite fixpoint is the optimum, and F^k(x) increases to it on the states where it is finite.
        for (double delta : kDeltas) {
          for (std::size_t k = 0; k < free.size(); ++k)
            val[static_cast<std::size_t>(free[k])] = std::max(from_below[k], down(candidate[k] * (1.0 - delta)));
          certified = std::all_of(free.begin(), free.end(), [&](int i) { return F(i, val, false) >= val[static_cast<std::size_t>(i)]; });
          if (certified) break;
        }
        if (certified) {
          ++out.certified;
        } else {  // back to the sound iterate, and on from there
          for (std::size_t k = 0; k < free.size(); ++k) val[static_cast<std::size_t>(free[k])] = from_below[k];
          ++out.iterated;
          if (!sweeps(free, val, false, max_sweeps)) out.converged = false;
        }
        continue;
      }
      // x >= 0 with F_max(x) <= x (rounded up) is above the least fixpoint, which E_max is
      // (Knaster-Tarski; value iteration from 0 converges to it). Inflating x to x (1 + d) + d
      // passes when F_max(x) - x <= d / (1 + d) (before rounding).
      for (double delta : kDeltas) {
        for (std::size_t k = 0; k < free.size(); ++k)
          val[static_cast<std::size_t>(free[k])] = up(add_up(mul_up(candidate[k], 1.0 + delta), delta));
        certified = std::all_of(free.begin(), free.end(), [&](int i) { return F(i, val, true) <= val[static_cast<std::size_t>(i)]; });
        if (certified) break;
      }
      if (certified) {
        ++out.certified;
      } else {  // no finite bound proved: infinite, honestly
        for (int i : members) val[static_cast<std::size_t>(i)] = kInf;
        ++out.unbounded;
      }
    }
  }
  return out;
}

}  // namespace mrsc::solver
