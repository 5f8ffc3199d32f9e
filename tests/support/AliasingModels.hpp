// Models of the engine tests (Monte Carlo, brute force), built in code: the three aliasing models of the issue
// (examples/aliasing/*.yaml) and small models whose P(success) is known by construction.
#pragma once

#include "mrsc/model/Model.hpp"

namespace mrsc::test {

// S0 gives <y> or <x>, <a> in S0 leads to S1; S1 gives <x> or <z>, <b> in S1 leads to the terminal
// S2; unlisted actions fail. Controllers as in the issue.
Model stateless(int robots);        // P(success) = 1/2, 1/4 for 1, 2 robots
Model internal_state(int robots);   // 1, 2/3, 3/7 for 1, 2, 3 robots
Model communication(int robots);    // stuck, 2/3, 3/7 for 1, 2, 3 robots

// One robot, S0 always gives <x>, Act(<x>, *, {}, <a>) = 1 and <a> in S0 leads to the terminal S1
// with probability p, else fails: every trial ends in round 1 and P(success) = p exactly.
Model bernoulli(const char* p);

StateId state(const Model& m, const char* name);

}  // namespace mrsc::test
