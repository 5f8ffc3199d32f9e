// The aliasing checks of a population world (Section 5.2.3.1): task states whose targets look the
// same to a robot but need different switches, and Act rules whose switch helps in one and harms in another.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/checks/Finding.hpp"

#include <vector>

namespace mrsc {

// A switch of a robot from role r to role y helps towards a child c of s when c's target has less
// of r and more of y than s's; otherwise, at s's target, it moves the allocation away from s and c.
bool switch_helps(const Model& model, StateId s, int from_role, int to_role);

// aliased-targets (warning): two task states with identical observation profiles whose next
// targets need different switches: a stateless, non-communicating controller cannot tell which to do.
// troublesome-aliasing (warning; a note when the rule names an internal state or needs messages, which
// may guard it): an Act rule whose observation occurs at two task states' targets and whose switch helps
// towards the next target in one and not in the other.
std::vector<Finding> check_population(const Model& model);

}  // namespace mrsc
