// The static reachability analysis of verifier/checks/ControllerReach.hpp.
// Task states in topological order, then internal states, messages and rules; no chain is built.
#include "mrsc/verifier/checks/ControllerReach.hpp"

#include "mrsc/model/Errors.hpp"

#include <algorithm>
#include <deque>

namespace mrsc {

namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

bool includes_sorted(const std::vector<MessageId>& big, const std::vector<MessageId>& small) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

std::vector<char> reachable_states(const Model& m) {
  std::vector<char> seen(z(m.state_count()), 0);
  std::deque<StateId> queue{m.task.start};
  seen[z(m.task.start)] = 1;
  while (!queue.empty()) {
    StateId u = queue.front();
    queue.pop_front();
    for (StateId v : m.task.children[z(u)])
      if (!seen[z(v)]) {
        seen[z(v)] = 1;
        queue.push_back(v);
      }
  }
  return seen;
}

// Kahn's algorithm over the reachable part of the task DAG.
std::vector<StateId> topological_order(const Model& m, const std::vector<char>& reachable) {
  std::vector<int> indegree(z(m.state_count()), 0);
  for (const auto& e : m.task.edges)
    if (reachable[z(e.from)]) ++indegree[z(e.to)];
  std::vector<StateId> order;
  std::deque<StateId> queue;
  for (StateId s = 0; s < m.state_count(); ++s)
    if (reachable[z(s)] && indegree[z(s)] == 0) queue.push_back(s);
  while (!queue.empty()) {
    StateId u = queue.front();
    queue.pop_front();
    order.push_back(u);
    for (StateId v : m.task.children[z(u)])
      if (--indegree[z(v)] == 0) queue.push_back(v);
  }
  return order;
}

bool observes(const Model& m, StateId s, ObsId x) { return !m.task.is_terminal(s) && m.world.O.probability_exact(s, x).exact() > 0; }

}  // namespace

int shadowing_istate_rule(const Controller& c, int rule) {
  const IStateRule& r = c.istate[z(rule)];
  for (int k = 0; k < rule; ++k) {
    const IStateRule& e = c.istate[z(k)];
    if (e.on == r.on && e.p.is_one() && (e.in == kAnyIState || e.in == r.in)) return k;
  }
  return -1;
}

int shadowing_comm_rule(const Controller& c, int rule) {
  const CommRule& r = c.comm[z(rule)];
  for (int k = 0; k < rule; ++k) {
    const CommRule& e = c.comm[z(k)];
    if (e.on == r.on && e.p.is_one()) return k;
  }
  return -1;
}

int shadowing_act_rule(const Controller& c, int rule) {
  const ActRule& r = c.act[z(rule)];
  for (int k = 0; k < rule; ++k) {
    const ActRule& e = c.act[z(k)];
    if (e.on == r.on && e.p.is_one() && (e.in == kAnyIState || e.in == r.in) && includes_sorted(r.needs, e.needs)) return k;
  }
  return -1;
}

std::vector<MessageId> own_messages(const Model& model, const ControllerReach& reach, StateId s, ObsId x) {
  const Controller& c = *model.controller;
  std::vector<MessageId> own;
  for (std::size_t k = 0; k < c.comm.size(); ++k)
    if (c.comm[k].on == x && reach.comm.fires_in[k][z(s)]) own.push_back(c.comm[k].send);
  std::sort(own.begin(), own.end());
  own.erase(std::unique(own.begin(), own.end()), own.end());
  return own;
}

bool messages_receivable(const Model& model, const ControllerReach& reach, StateId s, ObsId x, const std::vector<MessageId>& needs) {
  if (needs.empty()) return true;
  for (MessageId c : needs)
    if (!reach.sendable[z(s)][z(c)]) return false;
  const auto own = own_messages(model, reach, s, x);
  bool self_helps = std::any_of(needs.begin(), needs.end(), [&](MessageId c) { return std::binary_search(own.begin(), own.end(), c); });
  // Every other robot sends at most one message; the acting robot at most one, on its own x.
  const long others = static_cast<long>(model.robots) - 1;
  return static_cast<long>(needs.size()) - (self_helps ? 1 : 0) <= others;
}

bool action_correct(const Model& model, StateId s, ActionId a) {
  if (model.task.is_terminal(s)) return false;
  const ActionEffect* e = model.world.P.find(s, a);
  if (!e) return false;
  for (const auto& o : e->outcomes)
    if (o.kind == Outcome::Kind::Task && !o.p.is_zero() && model.task.is_edge(s, o.target)) return true;
  return false;
}

ControllerReach controller_reach(const Model& model) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller");
  const Controller& c = *model.controller;
  const int S = model.state_count();
  const int M = c.istates.size();
  const int C = c.messages.size();
  ControllerReach r;
  r.task_reachable = reachable_states(model);

  std::vector<std::vector<StateId>> parents(z(S));
  for (const auto& e : model.task.edges)
    if (r.task_reachable[z(e.from)]) parents[z(e.to)].push_back(e.from);
  const std::vector<StateId> order = topological_order(model, r.task_reachable);

  auto occurs = [&](StateId s, ObsId x) { return r.task_reachable[z(s)] && observes(model, s, x); };

  // Comm rules and the messages each state can carry.
  r.comm.fires_in.assign(c.comm.size(), std::vector<char>(z(S), 0));
  r.comm.shadowed_by.assign(c.comm.size(), -1);
  r.sendable.assign(z(S), std::vector<char>(z(C), 0));
  for (std::size_t k = 0; k < c.comm.size(); ++k) {
    r.comm.shadowed_by[k] = shadowing_comm_rule(c, static_cast<int>(k));
    if (c.comm[k].p.is_zero() || r.comm.shadowed_by[k] >= 0) continue;
    for (StateId s = 0; s < S; ++s)
      if (occurs(s, c.comm[k].on)) {
        r.comm.fires_in[k][z(s)] = 1;
        r.sendable[z(s)][z(c.comm[k].send)] = 1;
      }
  }

  // Internal states, in topological order of the task.
  r.istate.fires_in.assign(c.istate.size(), std::vector<char>(z(S), 0));
  r.istate.shadowed_by.assign(c.istate.size(), -1);
  std::vector<char> istate_live(c.istate.size(), 0);
  for (std::size_t k = 0; k < c.istate.size(); ++k) {
    r.istate.shadowed_by[k] = shadowing_istate_rule(c, static_cast<int>(k));
    istate_live[k] = !c.istate[k].p.is_zero() && r.istate.shadowed_by[k] < 0;
  }
  r.held.assign(z(S), std::vector<char>(z(M), 0));
  for (StateId s : order) {
    auto& h = r.held[z(s)];
    if (s == model.task.start) h[z(c.initial)] = 1;
    for (StateId u : parents[z(s)])
      for (int m = 0; m < M; ++m)
        if (r.held[z(u)][z(m)]) h[z(m)] = 1;
    if (model.task.is_terminal(s)) continue;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = 0; k < c.istate.size(); ++k) {
        const IStateRule& rule = c.istate[k];
        if (!istate_live[k] || !observes(model, s, rule.on)) continue;
        if (rule.in != kAnyIState && !h[z(rule.in)]) continue;
        if (!h[z(rule.to)]) {
          h[z(rule.to)] = 1;
          changed = true;
        }
      }
    }
  }
  r.istate_held.assign(z(M), 0);
  for (StateId s = 0; s < S; ++s)
    if (r.task_reachable[z(s)])
      for (int m = 0; m < M; ++m)
        if (r.held[z(s)][z(m)]) r.istate_held[z(m)] = 1;
  for (std::size_t k = 0; k < c.istate.size(); ++k) {
    if (!istate_live[k]) continue;
    const IStateRule& rule = c.istate[k];
    for (StateId s = 0; s < S; ++s)
      if (occurs(s, rule.on) && (rule.in == kAnyIState || r.held[z(s)][z(rule.in)])) r.istate.fires_in[k][z(s)] = 1;
  }

  // Act rules and the actions each state can see chosen.
  r.act.fires_in.assign(c.act.size(), std::vector<char>(z(S), 0));
  r.act.shadowed_by.assign(c.act.size(), -1);
  r.choosable.assign(z(S), std::vector<char>(z(model.world.actions.size()), 0));
  for (std::size_t k = 0; k < c.act.size(); ++k) {
    const ActRule& rule = c.act[k];
    r.act.shadowed_by[k] = shadowing_act_rule(c, static_cast<int>(k));
    if (rule.p.is_zero() || r.act.shadowed_by[k] >= 0) continue;
    for (StateId s = 0; s < S; ++s) {
      if (!occurs(s, rule.on)) continue;
      if (rule.in != kAnyIState && !r.held[z(s)][z(rule.in)]) continue;
      if (!messages_receivable(model, r, s, rule.on, rule.needs)) continue;
      r.act.fires_in[k][z(s)] = 1;
      r.choosable[z(s)][z(rule.action)] = 1;
    }
  }

  r.ancestor_choosable.assign(z(S), std::vector<char>(z(model.world.actions.size()), 0));
  for (StateId s : order)
    for (StateId p : parents[z(s)])
      for (std::size_t a = 0; a < r.ancestor_choosable[z(s)].size(); ++a)
        if (r.choosable[z(p)][a] || r.ancestor_choosable[z(p)][a]) r.ancestor_choosable[z(s)][a] = 1;

  // Why a rule never fires: the first condition that fails everywhere.
  auto reason = [&](const std::vector<char>& fires, bool zero, int shadow, ObsId x, IStateId in, const std::vector<MessageId>* needs) {
    if (std::find(fires.begin(), fires.end(), 1) != fires.end()) return NeverFires::No;
    if (zero) return NeverFires::ZeroProbability;
    if (shadow >= 0) return NeverFires::Shadowed;
    std::vector<StateId> where;
    for (StateId s = 0; s < S; ++s)
      if (occurs(s, x)) where.push_back(s);
    if (where.empty()) return NeverFires::ObservationNeverOccurs;
    if (in != kAnyIState) {
      std::vector<StateId> keep;
      for (StateId s : where)
        if (r.held[z(s)][z(in)]) keep.push_back(s);
      if (keep.empty()) return NeverFires::IStateNeverHeld;
      where = keep;
    }
    if (needs) {
      for (StateId s : where) {
        bool all = std::all_of(needs->begin(), needs->end(), [&](MessageId m) { return r.sendable[z(s)][z(m)] != 0; });
        if (all) return NeverFires::TooFewRobots;
      }
      return NeverFires::MessageNeverSent;
    }
    return NeverFires::No;  // not reached: the rule would fire somewhere
  };
  for (std::size_t k = 0; k < c.istate.size(); ++k)
    r.istate.never.push_back(reason(r.istate.fires_in[k], c.istate[k].p.is_zero(), r.istate.shadowed_by[k], c.istate[k].on, c.istate[k].in, nullptr));
  for (std::size_t k = 0; k < c.comm.size(); ++k)
    r.comm.never.push_back(reason(r.comm.fires_in[k], c.comm[k].p.is_zero(), r.comm.shadowed_by[k], c.comm[k].on, kAnyIState, nullptr));
  for (std::size_t k = 0; k < c.act.size(); ++k)
    r.act.never.push_back(reason(r.act.fires_in[k], c.act[k].p.is_zero(), r.act.shadowed_by[k], c.act[k].on, c.act[k].in, &c.act[k].needs));
  return r;
}

}  // namespace mrsc
