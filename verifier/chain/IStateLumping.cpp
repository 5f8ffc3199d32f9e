// The coarsest bisimulation of internal states per task state (verifier/chain/IStateLumping.hpp),
// by naive partition refinement: the controllers have tens of internal states, so this costs nothing.
#include "mrsc/verifier/chain/IStateLumping.hpp"

#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <algorithm>
#include <tuple>

namespace mrsc {
namespace {

// Exact equality: two classes merge only when their numbers are the same. For doubles a difference
// in rounding keeps them apart, which only forgoes a reduction.
bool same(double a, double b) { return a == b; }
bool same(const mpq_class& a, const mpq_class& b) { return a == b; }
bool same(const Dual& a, const Dual& b) {
  if (a.v != b.v) return false;
  const std::size_t n = std::max(a.d.size(), b.d.size());
  for (std::size_t i = 0; i < n; ++i)
    if ((i < a.d.size() ? a.d[i] : 0.0) != (i < b.d.size() ? b.d[i] : 0.0)) return false;
  return true;
}
// Two enclosures merge only when both are the same single number: equal intervals may still be
// different functions of the parameters, and lumping must hold at every point of the box.
bool same(const Interval& a, const Interval& b) { return a.point() && b.point() && a.lo == b.lo; }
bool same(const RatFun& a, const RatFun& b) { return a == b; }  // the same function

template <class Scalar>
struct Entry {
  int group, block, act, message;  // group: which (task state, message set) the outcome is under
  Scalar p;
  auto key() const { return std::tie(group, block, act, message); }
};

// The task states a round from s can move the task to, transitively, s included: only there will
// these robots take further rounds.
template <class Scalar>
std::vector<StateId> future_of(const Model& model, EffectTable<Scalar>& effects, StateId s) {
  std::vector<char> seen(static_cast<std::size_t>(model.state_count()), 0);
  std::vector<StateId> order{s};
  seen[static_cast<std::size_t>(s)] = 1;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (ActionId a = 0; a < model.world.actions.size(); ++a)
      for (const auto& e : effects.of(order[i], nullptr, 0, a))
        if (e.kind == Effect<Scalar>::Kind::Move && !seen[static_cast<std::size_t>(e.target)]) {
          seen[static_cast<std::size_t>(e.target)] = 1;
          order.push_back(e.target);
        }
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace

void IStateLumping::canonicalize(StateId s, const std::uint32_t* n, std::uint32_t* out, std::size_t istates) const {
  if (trivial()) {
    if (out != n) std::copy(n, n + istates, out);
    return;
  }
  const auto& rep = representative[static_cast<std::size_t>(s)];
  // Representatives are the smallest member, so a forward pass never reads a slot it has written
  // for a later m (rep[m] <= m): accumulate into rep[m] after clearing m.
  for (std::size_t m = 0; m < istates; ++m) {
    const auto r = static_cast<std::size_t>(rep[m]);
    if (r == m) {
      out[m] = n[m];
    } else {
      std::uint32_t k = n[m];
      out[m] = 0;
      out[r] += k;
    }
  }
}

template <class Scalar>
IStateLumping lump_istates(const Model& model, RobotOutcomes<Scalar>& outcomes, EffectTable<Scalar>& effects) {
  const int M = model.controller->istates.size();
  const int states = model.state_count();
  IStateLumping out;
  if (M < 2) return out;
  std::vector<std::vector<IStateId>> rep(static_cast<std::size_t>(states));
  int merged = 0;

  for (StateId s = 0; s < states; ++s) {
    auto& r = rep[static_cast<std::size_t>(s)];
    r.resize(static_cast<std::size_t>(M));
    for (int m = 0; m < M; ++m) r[static_cast<std::size_t>(m)] = m;
    if (model.task.is_terminal(s)) continue;
    const std::vector<StateId> future = future_of(model, effects, s);

    std::vector<int> block(static_cast<std::size_t>(M), 0);
    int blocks = 1;
    std::vector<std::vector<Entry<Scalar>>> sig(static_cast<std::size_t>(M));
    for (;;) {
      for (int m = 0; m < M; ++m) {
        auto& e = sig[static_cast<std::size_t>(m)];
        e.clear();
        int group = 0;
        for (StateId f : future) {
          const auto& rules = outcomes.rules(f);
          const std::uint32_t mask = rules.relevant.empty() ? 0u : ((1u << rules.relevant.size()) - 1u);
          for (std::uint32_t S = 0;; S = (S - mask) & mask, ++group) {
            const std::size_t first = e.size();
            for (const auto& o : outcomes.outcomes(f, m, S)) {
              Entry<Scalar> x{group, block[static_cast<std::size_t>(o.next)], o.act, o.message, o.p};
              auto it = std::find_if(e.begin() + static_cast<std::ptrdiff_t>(first), e.end(), [&](const auto& y) { return y.key() == x.key(); });
              if (it == e.end()) e.push_back(x);
              else it->p += o.p;
            }
            e.erase(std::remove_if(e.begin() + static_cast<std::ptrdiff_t>(first), e.end(), [](const auto& y) { return is_zero(y.p); }), e.end());
            std::sort(e.begin() + static_cast<std::ptrdiff_t>(first), e.end(), [](const auto& a, const auto& b) { return a.key() < b.key(); });
            if (S == mask) break;
          }
          ++group;
        }
      }
      // Split every block by signature; the first member of each new block names it.
      std::vector<int> next(static_cast<std::size_t>(M), -1);
      std::vector<int> leaders;
      for (int m = 0; m < M; ++m) {
        const auto& a = sig[static_cast<std::size_t>(m)];
        for (int l : leaders) {
          const auto& b = sig[static_cast<std::size_t>(l)];
          if (block[static_cast<std::size_t>(l)] != block[static_cast<std::size_t>(m)] || a.size() != b.size()) continue;
          bool eq = true;
          for (std::size_t i = 0; eq && i < a.size(); ++i) eq = a[i].key() == b[i].key() && same(a[i].p, b[i].p);
          if (eq) {
            next[static_cast<std::size_t>(m)] = next[static_cast<std::size_t>(l)];
            break;
          }
        }
        if (next[static_cast<std::size_t>(m)] < 0) {
          next[static_cast<std::size_t>(m)] = static_cast<int>(leaders.size());
          leaders.push_back(m);
        }
      }
      block.swap(next);
      const int now = static_cast<int>(leaders.size());
      if (now == blocks) {
        for (int m = 0; m < M; ++m) r[static_cast<std::size_t>(m)] = leaders[static_cast<std::size_t>(block[static_cast<std::size_t>(m)])];
        merged += M - now;
        break;
      }
      blocks = now;
    }
  }
  if (merged > 0) {
    out.representative = std::move(rep);
    out.merged = merged;
  }
  return out;
}

template IStateLumping lump_istates<double>(const Model&, RobotOutcomes<double>&, EffectTable<double>&);
template IStateLumping lump_istates<mpq_class>(const Model&, RobotOutcomes<mpq_class>&, EffectTable<mpq_class>&);
template IStateLumping lump_istates<Dual>(const Model&, RobotOutcomes<Dual>&, EffectTable<Dual>&);
template IStateLumping lump_istates<Interval>(const Model&, RobotOutcomes<Interval>&, EffectTable<Interval>&);
template IStateLumping lump_istates<RatFun>(const Model&, RobotOutcomes<RatFun>&, EffectTable<RatFun>&);

}  // namespace mrsc
