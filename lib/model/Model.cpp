// Small queries over the plain model (O lookups, edge tests); nothing here interprets semantics.
// The round itself is defined in docs/semantics.md and implemented by the engines.
#include "mrsc/model/Model.hpp"

#include <algorithm>

namespace mrsc {

double ObservationFunction::probability(StateId s, ObsId x) const {
  for (const auto& w : of(s))
    if (w.obs == x) return w.p.value();
  return 0.0;
}

Probability ObservationFunction::probability_exact(StateId s, ObsId x) const {
  for (const auto& w : of(s))
    if (w.obs == x) return w.p;
  return Probability::zero();
}

Probability ObservationFunction::nothing(StateId s) const {
  mpq_class rest(1);
  for (const auto& w : of(s)) rest -= w.p.exact();
  if (sgn(rest) < 0) rest = 0;  // sums within the validator's tolerance above 1
  return Probability(rest);
}

bool ShareCondition::holds(const mpq_class& share) const {
  switch (op) {
    case Op::Less: return share < value;
    case Op::LessEqual: return share <= value;
    case Op::Greater: return share > value;
    case Op::GreaterEqual: return share >= value;
    case Op::Equal: return share == value;
    case Op::NotEqual: return share != value;
  }
  return false;
}

const ActionEffect* TransitionFunction::find(StateId s, ActionId a) const {
  for (const auto& e : by_state.at(static_cast<std::size_t>(s)))
    if (e.action == a) return &e;
  return nullptr;
}

void TaskDag::finalize(int state_count) {
  terminal.assign(static_cast<std::size_t>(state_count), 0);
  for (StateId t : terminals) terminal.at(static_cast<std::size_t>(t)) = 1;
  children.assign(static_cast<std::size_t>(state_count), {});
  for (const auto& e : edges) children.at(static_cast<std::size_t>(e.from)).push_back(e.to);
}

bool TaskDag::is_edge(StateId u, StateId v) const {
  const auto& c = children.at(static_cast<std::size_t>(u));
  return std::find(c.begin(), c.end(), v) != c.end();
}

}  // namespace mrsc
