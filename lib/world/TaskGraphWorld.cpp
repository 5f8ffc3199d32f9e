// O and P of a task-graph world read off the model's tables, with the task's verdict of step 5 of
// docs/semantics.md: `stay` and s itself change nothing, `fail` and non-edges fail, edges move.
#include "mrsc/world/TaskGraphWorld.hpp"

#include <algorithm>

namespace mrsc {

TaskGraphWorld::TaskGraphWorld(const Model& model)
    : model_(model), possible_(static_cast<std::size_t>(model.state_count())), listed_(static_cast<std::size_t>(model.state_count())) {
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    for (const auto& e : model.world.P.by_state.at(static_cast<std::size_t>(s))) listed_[static_cast<std::size_t>(s)].push_back(e.action);
    auto& set = possible_[static_cast<std::size_t>(s)];
    for (const auto& w : model.world.O.of(s))
      if (!w.p.is_zero() && std::find(set.begin(), set.end(), w.obs) == set.end()) set.push_back(w.obs);
  }
}

const std::string& TaskGraphWorld::role_name(RoleId) const {
  static const std::string kName = "robot";
  return kName;
}

std::vector<std::uint32_t> TaskGraphWorld::initial_roles() const { return {static_cast<std::uint32_t>(model_.robots)}; }

void TaskGraphWorld::observe(StateId s, const std::uint32_t*, RoleId, std::vector<ObservationChance<Probability>>& out) const {
  out.clear();
  for (const auto& w : model_.world.O.of(s))
    if (!w.p.is_zero()) out.push_back({w.obs, w.p});
}

const std::vector<ObsId>& TaskGraphWorld::possible_observations(StateId s) const { return possible_.at(static_cast<std::size_t>(s)); }

void TaskGraphWorld::apply(StateId s, const std::uint32_t*, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const {
  using K = ActionOutcome<Probability>::Kind;
  out.clear();
  const ActionEffect* listed = model_.world.P.find(s, a);
  if (!listed) {
    out.push_back({model_.world.P.unlisted == UnlistedPolicy::Fail ? K::Failure : K::Stay, -1, own, Probability::one()});
    return;
  }
  for (const Outcome& o : listed->outcomes) {
    if (o.p.is_zero()) continue;
    switch (o.kind) {
      case Outcome::Kind::Stay: out.push_back({K::Stay, -1, own, o.p}); break;
      case Outcome::Kind::Fail: out.push_back({K::Failure, -1, own, o.p}); break;
      case Outcome::Kind::Task:
        if (o.target == s) out.push_back({K::Stay, -1, own, o.p});
        else if (!model_.task.is_edge(s, o.target)) out.push_back({K::Failure, -1, own, o.p});  // leaves the task (Section 3.3)
        else if (model_.task.is_terminal(o.target)) out.push_back({K::Success, o.target, own, o.p});
        else out.push_back({K::Move, o.target, own, o.p});
        break;
    }
  }
}

const std::vector<ActionId>& TaskGraphWorld::listed_actions(StateId s) const { return listed_.at(static_cast<std::size_t>(s)); }

bool TaskGraphWorld::inert(StateId s, RoleId, ActionId a) const {
  // A round from s can only move along task edges, so the states to check are s's descendants.
  std::vector<char> seen(static_cast<std::size_t>(model_.state_count()), 0);
  std::vector<StateId> work{s};
  seen[static_cast<std::size_t>(s)] = 1;
  while (!work.empty()) {
    StateId t = work.back();
    work.pop_back();
    if (model_.task.is_terminal(t)) continue;
    const ActionEffect* e = model_.world.P.find(t, a);
    if (!e) {
      if (model_.world.P.unlisted != UnlistedPolicy::Stay) return false;
    } else {
      for (const Outcome& o : e->outcomes)
        if (!o.p.is_zero() && !(o.kind == Outcome::Kind::Stay || (o.kind == Outcome::Kind::Task && o.target == t))) return false;
    }
    for (StateId c : model_.task.children[static_cast<std::size_t>(t)])
      if (!seen[static_cast<std::size_t>(c)]) {
        seen[static_cast<std::size_t>(c)] = 1;
        work.push_back(c);
      }
  }
  return true;
}

std::vector<ObservationChance<Probability>> TaskGraphWorld::observation_profile(StateId s) const {
  std::vector<ObservationChance<Probability>> out;
  if (!model_.task.is_terminal(s)) observe(s, nullptr, 0, out);
  return out;
}

}  // namespace mrsc
