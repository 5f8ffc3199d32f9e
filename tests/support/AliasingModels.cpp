// The test models of AliasingModels.hpp, through the test ModelBuilder (no YAML reader needed).
// Kept identical to examples/aliasing/*.yaml so that library and CLI tests check the same numbers.
#include "support/AliasingModels.hpp"

#include "support/ModelBuilder.hpp"

#include <string>

namespace mrsc::test {
namespace {

ModelBuilder aliasing_world(int robots) {
  ModelBuilder b;
  b.robots(robots)
      .unlisted(UnlistedPolicy::Fail)
      .state("S0").state("S1").terminal("S2")
      .edge("S0", "S1").edge("S1", "S2")
      .observe("S0", "<y>", q("1/2")).observe("S0", "<x>", q("1/2"))
      .outcome("S0", "<a>", "S1", q("1"))
      .observe("S1", "<x>", q("1/2")).observe("S1", "<z>", q("1/2"))
      .outcome("S1", "<b>", "S2", q("1"));
  return b;
}

}  // namespace

Model stateless(int robots) {
  return aliasing_world(robots).act_rule("<y>", "*", {}, "<a>", q("1")).act_rule("<x>", "*", {}, "<b>", q("1")).build();
}

Model internal_state(int robots) {
  return aliasing_world(robots)
      .istate_rule("m0", "<z>", "m1", q("1"))
      .act_rule("<y>", "m0", {}, "<a>", q("1"))
      .act_rule("<x>", "m1", {}, "<b>", q("1"))
      .build();
}

Model communication(int robots) {
  return aliasing_world(robots)
      .comm_rule("<z>", "c0", q("1"))
      .act_rule("<y>", "*", {}, "<a>", q("1"))
      .act_rule("<x>", "*", {"c0"}, "<b>", q("1"))
      .build();
}

Model bernoulli(const char* p) {
  const Probability success = q(p);
  ModelBuilder b;
  b.robots(1).state("S0").terminal("S1").edge("S0", "S1").observe("S0", "<x>", q("1"));
  b.outcome("S0", "<a>", "S1", success);
  if (!success.is_one()) b.outcome("S0", "<a>", "fail", Probability(1 - success.exact()));
  return b.act_rule("<x>", "*", {}, "<a>", q("1")).build();
}

StateId state(const Model& m, const char* name) { return *m.world.states.find(name); }

}  // namespace mrsc::test
