// Fig. 4.4 (baseline Act rules) and Fig. 4.6 lines 3-17 and 19 (X_c, X_a, X_m and the pick), as the
// synthesis of Section 4.2.4 and `mrsc color` use them.
#include "mrsc/verifier/checks/CommunicationSets.hpp"

#include "mrsc/verifier/checks/Observability.hpp"

#include <algorithm>

namespace mrsc {

namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }

bool leads_to(const Model& m, StateId u, ActionId a, StateId v) {
  const ActionEffect* e = m.world.P.find(u, a);
  if (!e) return false;
  for (const auto& o : e->outcomes)
    if (o.kind == Outcome::Kind::Task && o.target == v && !o.p.is_zero()) return true;
  return false;
}
}  // namespace

std::vector<ActRule> baseline_act_rules(const Model& model) {
  std::vector<ActRule> rules;
  for (const TaskEdge& e : model.task.edges) {
    if (model.task.is_terminal(e.from)) continue;
    for (const auto& w : model.world.O.of(e.from)) {
      if (w.p.is_zero()) continue;
      for (const ActionEffect& eff : model.world.P.by_state[z(e.from)]) {
        if (!leads_to(model, e.from, eff.action, e.to)) continue;
        const auto& trigger = model.world.action_specs[z(eff.action)].trigger;
        if (trigger && *trigger != w.obs) continue;
        bool seen = std::any_of(rules.begin(), rules.end(), [&](const ActRule& r) { return r.on == w.obs && r.action == eff.action; });
        if (seen) continue;
        ActRule r;
        r.on = w.obs;
        r.in = kAnyIState;
        r.action = eff.action;
        r.p = Probability::one();
        rules.push_back(r);
      }
    }
  }
  return rules;
}

std::vector<ActRule> action_rules_for_coloring(const Model& model, bool* from_controller) {
  if (from_controller) *from_controller = model.controller.has_value();
  if (!model.controller) return baseline_act_rules(model);
  std::vector<ActRule> rules;
  for (const ActRule& r : model.controller->act)
    if (!r.p.is_zero()) rules.push_back(r);
  return rules;
}

CommunicationPlan communication_sets(const Model& model, const std::vector<ActRule>& act_rules) {
  const auto sets = observation_sets(model);
  const auto unique = unique_observations(model);
  CommunicationPlan plan;
  plan.by_state.resize(z(model.state_count()));
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    StateCommSets& out = plan.by_state[z(s)];
    out.unique = unique[z(s)];
    for (ObsId x : sets[z(s)]) {
      bool acts = false;
      for (const ActRule& r : act_rules) {
        if (r.on != x || r.p.is_zero()) continue;
        for (StateId v : model.task.children[z(s)])
          if (leads_to(model, s, r.action, v)) acts = true;
      }
      if (acts) out.action.push_back(x);
    }
    bool covered = std::includes(out.unique.begin(), out.unique.end(), out.action.begin(), out.action.end());
    if (!covered) out.message = out.unique;
  }
  return plan;
}

std::vector<PickedObservation> pick_message_observations(const Model& model, const CommunicationPlan& plan) {
  std::vector<PickedObservation> picks;
  for (StateId s = 0; s < model.state_count(); ++s) {
    const auto& xm = plan.of(s).message;
    if (xm.empty()) continue;
    ObsId best = xm.front();
    for (ObsId x : xm) {
      const mpq_class p = model.world.O.probability_exact(s, x).exact();
      const mpq_class q = model.world.O.probability_exact(s, best).exact();
      if (p > q || (p == q && model.obs_name(x) < model.obs_name(best))) best = x;
    }
    picks.push_back({s, best});
  }
  return picks;
}

std::vector<PickedObservation> all_message_observations(const CommunicationPlan& plan) {
  std::vector<PickedObservation> out;
  for (std::size_t s = 0; s < plan.by_state.size(); ++s)
    for (ObsId x : plan.by_state[s].message) out.push_back({static_cast<StateId>(s), x});
  return out;
}

}  // namespace mrsc
