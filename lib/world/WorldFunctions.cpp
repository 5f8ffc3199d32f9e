// The double-precision forms of O and P, converted from the exact ones (a world with a faster way
// overrides them), and make_world(), the one place that picks the kind of world of a model.
#include "mrsc/world/WorldFunctions.hpp"

#include "mrsc/world/PopulationWorld.hpp"
#include "mrsc/world/TaskGraphWorld.hpp"

namespace mrsc {

void WorldFunctions::observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const {
  std::vector<ObservationChance<Probability>> exact;
  observe(s, roles, own, exact);
  out.clear();
  for (const auto& c : exact) out.push_back({c.obs, c.p.value()});
}

void WorldFunctions::apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const {
  std::vector<ActionOutcome<Probability>> exact;
  apply(s, roles, own, a, exact);
  out.clear();
  for (const auto& o : exact)
    out.push_back({static_cast<ActionOutcome<double>::Kind>(o.kind), o.task, o.role, o.p.value()});
}

std::unique_ptr<WorldFunctions> make_world(const Model& model) {
  if (model.population) return std::make_unique<PopulationWorld>(model);
  return std::make_unique<TaskGraphWorld>(model);
}

}  // namespace mrsc
