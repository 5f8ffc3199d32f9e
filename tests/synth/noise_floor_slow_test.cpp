// The dissertation's order of the four classes on Construction Task 1 at its full size (8 robots), with
// every synthesis option at its default (`--noise-floor auto`); label slow: method 2 runs once per
// candidate floor with chains of thousands of states. noise_floor_test.cpp checks the same with 3 robots.
#include <catch2/catch.hpp>

#include "synth/Fixtures.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"

using namespace mrsc;
using namespace mrsc::synth;

namespace {
double synthesized(const Model& world, Method m) {
  SynthOptions o;
  o.method = m;
  return analyze(synthesize(world, o).model, {}).p_success.value;
}
}  // namespace

TEST_CASE("with default options Task 1 with 8 robots keeps the order: IS and Comm above PAct above NoIS", "[synth][noise-floor][order][slow]") {
  const Model world = test::example("examples/construction/task1-world.yaml");
  REQUIRE(world.robots == 8);
  const double nois = synthesized(world, Method::DActNoISNoComm);
  const double pact = synthesized(world, Method::PActNoISNoComm);
  const double comm = synthesized(world, Method::DActNoISComm);
  const double is = synthesized(world, Method::DActISNoComm);
  INFO("8 robots: NoIS " << nois << ", IS " << is << ", Comm " << comm << ", PAct " << pact);
  CHECK(is > pact);
  CHECK(comm > pact);
  CHECK(pact > nois);
}
