// The act types of the exact kernel (computed, the same in every kernel) and the interned role
// changes of a round, for the exact kernel's keys.
#include "mrsc/verifier/chain/ActTypes.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mrsc {

ActTypes::ActTypes(const Model& model, bool track_rules, bool with_roles)
    : model_(model),
      track_rules_(track_rules),
      with_roles_(with_roles),
      istates_(std::max(1, model.controller->istates.size())),
      bases_(std::max(1, track_rules ? static_cast<int>(model.controller->act.size()) : model.world.actions.size())) {}

int ActTypes::of(RoleId role, IStateId next, int base) const {
  if (!with_roles_) return base;
  if (role < 0 || next < 0 || next >= istates_ || base < 0 || base >= bases_)
    throw std::logic_error("act type of role " + std::to_string(role) + ", internal state " + std::to_string(next) + ", " +
                        (track_rules_ ? "Act rule " : "action ") + std::to_string(base) + ": out of range");
  return (role * istates_ + next) * bases_ + base;
}

std::size_t MoveTable::Hash::operator()(const std::vector<RoleMove>& v) const noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& m : v) {
    for (std::uint64_t x : {static_cast<std::uint64_t>(m.act), static_cast<std::uint64_t>(m.role), static_cast<std::uint64_t>(m.count)}) {
      h ^= x;
      h *= 1099511628211ull;
    }
  }
  return static_cast<std::size_t>(h ^ (h >> 29));
}

int MoveTable::add(int moves, int act, RoleId role) {
  const std::uint32_t key[3] = {static_cast<std::uint32_t>(moves), static_cast<std::uint32_t>(act), static_cast<std::uint32_t>(role)};
  int& added = added_[std::span<const std::uint32_t>(key, 3)];
  if (added != 0) return added - 1;
  std::vector<RoleMove> v = moves_[static_cast<std::size_t>(moves)];
  auto it = std::find_if(v.begin(), v.end(), [&](const RoleMove& m) { return m.act == act && m.role == role; });
  if (it != v.end()) ++it->count;
  else v.push_back(RoleMove{act, role, 1});
  std::sort(v.begin(), v.end());
  auto [slot, fresh] = index_.try_emplace(v, static_cast<int>(moves_.size()));
  if (fresh) moves_.push_back(v);
  added = slot->second + 1;  // no insertion into added_ since the reference was taken
  return slot->second;
}

}  // namespace mrsc
