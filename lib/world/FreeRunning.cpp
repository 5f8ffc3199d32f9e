// FreeRunning: the inner world's outcomes with every task verdict turned into "stay", outcomes
// that then coincide merged, so the allocation process is exactly the inner world's.
#include "mrsc/world/FreeRunning.hpp"

namespace mrsc {
namespace {

template <class Number>
void keep_roles_only(std::vector<ActionOutcome<Number>>& out) {
  std::vector<ActionOutcome<Number>> merged;
  for (auto& o : out) {
    o.kind = ActionOutcome<Number>::Kind::Stay;
    o.task = -1;
    bool found = false;
    for (auto& m : merged)
      if (m.role == o.role) {
        if constexpr (std::is_same_v<Number, Probability>) m.p = Probability(m.p.exact() + o.p.exact());
        else m.p += o.p;
        found = true;
      }
    if (!found) merged.push_back(o);
  }
  out.swap(merged);
}

}  // namespace

void FreeRunning::apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const {
  inner_.apply(s, roles, own, a, out);
  keep_roles_only(out);
}

void FreeRunning::apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const {
  inner_.apply(s, roles, own, a, out);
  keep_roles_only(out);
}

bool FreeRunning::inert(StateId s, RoleId own, ActionId a) const {
  // Without verdicts only role changes count: none in a task-graph world; in a population world an
  // action the inner world calls inert changes no role (a switch to one's own role, or p = 0).
  return !inner_.roles_matter() || inner_.inert(s, own, a);
}

}  // namespace mrsc
