// The act types of the exact round kernel: what the apply stage must know of an acting robot. In a
// task-graph world that is its action (or its Act rule, for --explain); in a population world also
// its role and new internal state, since the action changes its role (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/util/FlatKeyMap.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mrsc {

class ActTypes {
public:
  // track_rules: the base of a type is an Act rule index instead of an action id.
  // with_roles: types carry the robot's role and new internal state (WorldFunctions::roles_matter).
  ActTypes(const Model& model, bool track_rules, bool with_roles);

  // The act type of a robot of role `role`, new internal state `next`, firing `base`. With roles it
  // is a number computed from the three, not one handed out in the order they were first met: the
  // apply stage takes the acts sorted by type, and an order that depended on a kernel's history
  // made the chain depend on which thread computed which round (the sums' last bits, the order new
  // states were found). The same types now have the same numbers in every kernel.
  int of(RoleId role, IStateId next, int base) const;

  ActionId action(int t) const {
    const int b = base(t);
    return track_rules_ ? model_.controller->act[static_cast<std::size_t>(b)].action : b;
  }
  int base(int t) const { return with_roles_ ? t % bases_ : t; }
  RoleId role(int t) const { return with_roles_ ? t / (bases_ * istates_) : 0; }
  IStateId next(int t) const { return with_roles_ ? (t / bases_) % istates_ : -1; }
  bool with_roles() const { return with_roles_; }
  bool track_rules() const { return track_rules_; }

private:
  const Model& model_;
  bool track_rules_, with_roles_;
  int istates_, bases_;  // t = (role * istates_ + next) * bases_ + base
};

// Interned multisets of role changes made during one round (population worlds): which act types'
// robots ended in which role, and how many. Id 0 is "no change"; a task-graph world never leaves it.
struct RoleMove {
  int act = -1;
  RoleId role = 0;
  std::uint32_t count = 0;
  friend auto operator<=>(const RoleMove&, const RoleMove&) = default;
};

class MoveTable {
public:
  MoveTable() : moves_(1) {}
  // `moves` plus one robot of act type `act` changing to role `role`.
  int add(int moves, int act, RoleId role);
  const std::vector<RoleMove>& of(int id) const { return moves_[static_cast<std::size_t>(id)]; }

private:
  struct Hash {
    std::size_t operator()(const std::vector<RoleMove>& v) const noexcept;
  };
  std::vector<std::vector<RoleMove>> moves_;
  std::unordered_map<std::vector<RoleMove>, int, Hash> index_;
  // (moves, act, role) -> id + 1: the three words whole (one 64-bit key of them shifted together
  // could collide once act types pass 2^24 or roles 2^8), in a flat map since the apply stage asks
  // for every role change it sums.
  FlatKeyMap<int> added_;
};

}  // namespace mrsc
