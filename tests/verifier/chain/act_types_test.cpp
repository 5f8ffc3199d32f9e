// The role changes of a round (MoveTable, verifier/chain/ActTypes.hpp): one id per multiset of
// (act type, new role, count), whatever the order the changes were added in.
#include "mrsc/verifier/chain/ActTypes.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace mrsc;

TEST_CASE("MoveTable gives one id per multiset of role changes, and never mixes up two of them", "[chain]") {
  MoveTable t;
  const int a = t.add(0, 3, 1);  // {(3 -> role 1) x1}
  const int b = t.add(0, 5, 0);  // {(5 -> role 0) x1}
  CHECK(a != 0);
  CHECK(b != a);
  // The same multiset reached in either order has one id.
  CHECK(t.add(a, 5, 0) == t.add(b, 3, 1));
  CHECK(t.add(a, 3, 1) != t.add(a, 5, 0));
  const std::vector<RoleMove> twice{RoleMove{3, 1, 2}};
  CHECK(t.of(t.add(a, 3, 1)) == twice);
  // Large act types and roles: a key made of the three numbers shifted into one word would take
  // (moves 1, act 0, role 0) for (moves 0, act 2^24, role 0) and return the wrong multiset.
  MoveTable u;
  const int big = u.add(0, 1 << 24, 0);
  REQUIRE(big == 1);
  const int both = u.add(1, 0, 0);
  CHECK(both != big);
  CHECK(u.of(both).size() == 2);
  const int role_big = u.add(0, 0, 256);
  CHECK(u.of(role_big) == std::vector<RoleMove>{RoleMove{0, 256, 1}});
  CHECK(u.of(u.add(0, 1, 0)) == std::vector<RoleMove>{RoleMove{1, 0, 1}});
}
