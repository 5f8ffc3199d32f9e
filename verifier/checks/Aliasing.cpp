// Finds troublesome perceptual aliasing and decides its guards (verifier/checks/Aliasing.hpp).
// Internal-state guards use the exact chain when it exists, else the static ControllerReach.
#include "mrsc/verifier/checks/Aliasing.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace mrsc {

namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }
}  // namespace

std::vector<std::vector<char>> chain_round_start_istates(const Model& model, const AbsorbingChain<double>& chain) {
  const int M = std::max(chain.istates, model.controller ? model.controller->istates.size() : 0);
  std::vector<std::vector<char>> held(z(model.state_count()), std::vector<char>(z(M), 0));
  for (int i = 0; i < chain.size(); ++i) {
    const std::uint32_t* n = chain.counts_of(i);
    const StateId s = chain.task_state[z(i)];
    auto& h = held[z(s)];
    for (int m = 0; m < chain.istates; ++m) {
      if (n[m] == 0) continue;
      if (chain.representative.empty()) {
        h[z(m)] = 1;
        continue;
      }
      // A lumped class (IStateLumping.hpp): its robots are in one of its members, which one is lost.
      const auto& rep = chain.representative[z(s)];
      int members = 0;
      for (int k = 0; k < chain.istates; ++k) members += rep[z(k)] == m;
      for (int k = 0; k < chain.istates; ++k)
        if (rep[z(k)] == m) h[z(k)] = members == 1 ? 1 : std::max<char>(h[z(k)], 2);
    }
  }
  return held;
}

std::vector<char> istates_after_update(const Controller& c, const std::vector<char>& round_start, ObsId x) {
  std::vector<char> after(round_start.size(), 0);
  for (std::size_t m0 = 0; m0 < round_start.size(); ++m0) {
    if (!round_start[m0]) continue;
    bool keep = true;  // no matching rule with p = 1 has been passed
    for (const IStateRule& r : c.istate) {
      if (r.on != x || (r.in != kAnyIState && z(r.in) != m0)) continue;
      if (!r.p.is_zero()) after[z(r.to)] = 1;
      if (r.p.is_one()) {
        keep = false;
        break;
      }
    }
    if (keep) after[m0] = 1;
  }
  return after;
}

bool action_can_fail(const Model& model, StateId s, ActionId a) {
  const ActionEffect* e = model.world.P.find(s, a);
  if (!e) return model.world.P.unlisted == UnlistedPolicy::Fail;
  for (const auto& o : e->outcomes) {
    if (o.p.is_zero()) continue;
    if (o.kind == Outcome::Kind::Fail) return true;
    if (o.kind == Outcome::Kind::Task && o.target != s && !model.task.is_edge(s, o.target)) return true;
  }
  return false;
}

AliasingReport find_aliasing(const Model& model, const ControllerReach& reach, const std::vector<std::vector<char>>* chain_start) {
  const Controller& c = *model.controller;
  const int S = model.state_count();
  AliasingReport out;
  auto observes = [&](StateId s, ObsId x) {
    return reach.task_reachable[z(s)] && !model.task.is_terminal(s) && model.world.O.probability_exact(s, x).exact() > 0;
  };

  // (x, a) is correct in s when some Act rule on x doing a fires in s and a is correct in s.
  auto correct_in = [&](ObsId x, ActionId a, StateId s) {
    if (!action_correct(model, s, a)) return false;
    for (std::size_t k = 0; k < c.act.size(); ++k)
      if (c.act[k].on == x && c.act[k].action == a && reach.act.fires_in[k][z(s)]) return true;
    return false;
  };

  for (std::size_t k = 0; k < c.act.size(); ++k) {
    const ActRule& r = c.act[k];
    // A rule that never fires anywhere is reported as unreachable-rule, not as aliasing.
    if (reach.act.never[k] != NeverFires::No) continue;
    std::vector<StateId> correct;
    for (StateId s = 0; s < S; ++s)
      if (observes(s, r.on) && correct_in(r.on, r.action, s)) correct.push_back(s);
    for (StateId si = 0; si < S; ++si) {
      if (!observes(si, r.on) || action_correct(model, si, r.action)) continue;
      AliasingCase a;
      a.rule = static_cast<int>(k);
      a.obs = r.on;
      a.action = r.action;
      a.wrong_state = si;
      a.correct_states = correct;
      a.can_fail = action_can_fail(model, si, r.action);
      if (r.in != kAnyIState) {
        a.istate_guard = true;
        if (!reach.held[z(si)][z(r.in)]) {
          a.istate_holds = true;
        } else if (chain_start) {
          // A "maybe" the static analysis rules out is a "no".
          std::vector<char> start = (*chain_start)[z(si)];
          for (std::size_t k = 0; k < start.size(); ++k)
            if (start[k] == 2 && !reach.held[z(si)][k]) start[k] = 0;
          a.istate_holds = !istates_after_update(c, start, r.on)[z(r.in)];
          // "Maybe held" (a lumped class) can prove the guard, never disprove it.
          a.istate_lumped = !a.istate_holds && std::find(start.begin(), start.end(), 2) != start.end();
          a.istate_exact = !a.istate_lumped;
        }
      }
      for (MessageId m : r.needs)
        if (!reach.sendable[z(si)][z(m)]) a.unsendable.push_back(m);
      a.messages_hold = !r.needs.empty() && !messages_receivable(model, reach, si, r.on, r.needs);
      // A rule that is wrong everywhere and guarded off here says nothing about this state.
      if (correct.empty() && a.guarded()) continue;
      out.cases.push_back(std::move(a));
    }
  }

  // Harmless: the pairs of states sharing x, less those a case above involves. Counted per observation
  // (pairs of states are never listed: that is quadratic in the states).
  std::vector<std::uint64_t> sharing(z(model.world.observations.size()), 0);
  for (StateId s = 0; s < S; ++s) {
    if (!reach.task_reachable[z(s)] || model.task.is_terminal(s)) continue;
    std::vector<ObsId> xs;
    for (const auto& w : model.world.O.of(s))
      if (!w.p.is_zero()) xs.push_back(w.obs);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    for (ObsId x : xs) ++sharing[z(x)];
  }
  std::vector<std::vector<const AliasingCase*>> by_obs(sharing.size());
  for (const AliasingCase& a : out.cases) by_obs[z(a.obs)].push_back(&a);
  std::uint64_t harmless = 0;
  for (std::size_t x = 0; x < sharing.size(); ++x) {
    std::unordered_set<std::uint64_t> involved;  // {s_i, s_j} as (min << 32 | max)
    for (const AliasingCase* a : by_obs[x])
      for (StateId sj : a->correct_states) {
        const auto lo = static_cast<std::uint64_t>(std::min(a->wrong_state, sj)), hi = static_cast<std::uint64_t>(std::max(a->wrong_state, sj));
        involved.insert(lo << 32 | hi);
      }
    harmless += sharing[x] * (sharing[x] - (sharing[x] > 0 ? 1 : 0)) / 2 - involved.size();
  }
  out.harmless = static_cast<int>(std::min<std::uint64_t>(harmless, static_cast<std::uint64_t>(std::numeric_limits<int>::max())));
  return out;
}

}  // namespace mrsc
