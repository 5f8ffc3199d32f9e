// The Section 3.5 taxonomy: class names parse and print, and classify() reads them off the rules.
#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/model/Model.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

TEST_CASE("all eight class names parse and print back", "[class]") {
  for (const char* name : {"DAct-NoIS-NoComm", "DAct-IS-NoComm", "DAct-NoIS-Comm", "DAct-IS-Comm", "PAct-NoIS-NoComm",
                           "PAct-IS-NoComm", "PAct-NoIS-Comm", "PAct-IS-Comm"}) {
    auto c = ControllerClass::parse(name);
    REQUIRE(c);
    CHECK(c->str() == name);
  }
  for (const char* bad : {"", "DAct", "DAct-IS", "Dact-IS-Comm", "DAct-IS-Comm-", "DAct-Comm-IS", "XAct-IS-Comm"}) {
    INFO(bad);
    CHECK_FALSE(ControllerClass::parse(bad));
  }
}

TEST_CASE("classify reads probabilistic action, internal state and communication off the rules", "[class]") {
  Controller c;
  CHECK(classify(c).str() == "DAct-NoIS-NoComm");
  c.act.push_back(ActRule{});
  CHECK(classify(c).str() == "DAct-NoIS-NoComm");
  c.act[0].p = Probability(mpq_class(1, 2));
  CHECK(classify(c).str() == "PAct-NoIS-NoComm");
  c.act[0].p = Probability::one();
  c.act[0].needs = {0};
  CHECK(classify(c).str() == "DAct-NoIS-Comm");
  c.istate.push_back(IStateRule{});
  CHECK(classify(c).str() == "DAct-IS-Comm");
  c.istate[0].p = Probability::zero();  // a rule that never fires does not make a controller IS
  CHECK(classify(c).str() == "DAct-NoIS-Comm");
}
