// The gradient optimizer against a fine grid search (101 x 101) on the two-parameter aliasing example,
// for the three objectives. Label slow: 30 000 exact gradient evaluations.
#include <catch2/catch.hpp>

#include "synth/Fixtures.hpp"
#include "synth/Grid.hpp"

TEST_CASE("the gradient optimizer reaches the optimum a fine grid search finds", "[synth][gradient][slow]") {
  mrsc::test::check_against_grid(mrsc::test::aliasing_world(2), 100);
}
