// The same world with the task's verdict taken away: the robots' allocation process on its own,
// which success and failure do not stop (docs/semantics.md, "Curves over time").
#pragma once

#include "mrsc/world/WorldFunctions.hpp"

namespace mrsc {

// Observations, roles and role changes are the inner world's; every applied action leaves the task
// state where it is, so the task never moves, succeeds or fails. The inner world must outlive it.
class FreeRunning final : public WorldFunctions {
public:
  explicit FreeRunning(const WorldFunctions& inner) : inner_(inner) {}

  int role_count() const override { return inner_.role_count(); }
  const std::string& role_name(RoleId r) const override { return inner_.role_name(r); }
  std::vector<std::uint32_t> initial_roles() const override { return inner_.initial_roles(); }
  bool roles_matter() const override { return inner_.roles_matter(); }
  void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<Probability>>& out) const override {
    inner_.observe(s, roles, own, out);
  }
  void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const override {
    inner_.observe(s, roles, own, out);
  }
  const std::vector<ObsId>& possible_observations(StateId s) const override { return inner_.possible_observations(s); }
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const override;
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const override;
  const std::vector<ActionId>& listed_actions(StateId s) const override { return inner_.listed_actions(s); }
  // Inert only when the action changes no role: the task no longer counts.
  bool inert(StateId s, RoleId own, ActionId a) const override;
  std::optional<Probability> idle_probability(RoleId own, ActionId a) const override { return inner_.idle_probability(own, a); }
  std::vector<ObservationChance<Probability>> observation_profile(StateId s) const override { return inner_.observation_profile(s); }

private:
  const WorldFunctions& inner_;
};

}  // namespace mrsc
