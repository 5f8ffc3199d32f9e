// The task-graph world of Chapter 3 (construction and every model with `world.states`): the world
// state is the task state s, O(s, x) and P(s, a, .) are the model file's tables (Eqs. 3.2, 3.3).
#pragma once

#include "mrsc/world/WorldFunctions.hpp"

namespace mrsc {

class TaskGraphWorld final : public WorldFunctions {
public:
  explicit TaskGraphWorld(const Model& model);

  int role_count() const override { return 1; }
  const std::string& role_name(RoleId) const override;
  std::vector<std::uint32_t> initial_roles() const override;
  bool roles_matter() const override { return false; }

  using WorldFunctions::apply;
  using WorldFunctions::observe;
  void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<Probability>>& out) const override;
  const std::vector<ObsId>& possible_observations(StateId s) const override;
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const override;
  const std::vector<ActionId>& listed_actions(StateId s) const override;
  bool inert(StateId s, RoleId own, ActionId a) const override;
  std::vector<ObservationChance<Probability>> observation_profile(StateId s) const override;

private:
  const Model& model_;
  std::vector<std::vector<ObsId>> possible_;  // by task state: {x : O(s, x) > 0}, in file order
  std::vector<std::vector<ActionId>> listed_;  // by task state: the actions of world.states.S.act
};

}  // namespace mrsc
