// Turns a construction layout into the plain mrsc model: O(s, x) and P(s, a, .) computed from the
// geometry and the noise of Sections 5.1.2.3-5.1.2.4 (derivation in docs/construction.md), exactly.
#pragma once

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/Sites.hpp"
#include "mrsc/model/Model.hpp"

#include <vector>

namespace mrsc::construction {

struct BuildOptions {
  // Also list every placement a controller could make on a perceivable pair (any colour, every
  // kind that fits the observation), not only the actions the task edges name.
  bool all_actions = false;
  // Override the layout's noise: no misreading, placements always succeed (perceive is kept).
  bool noise_off = false;
};

// The world, task DAG, robots and name of the layout; no controller. Actions are listed in the
// states where their trigger can be perceived; the world's unlisted policy is `stay`.
Model build_model(const Layout& layout, const BuildOptions& options = {});

// The noise build_model uses for these options.
Noise effective_noise(const Layout& layout, const BuildOptions& options);

// O(s, .) of one configuration as exact weights, by observation name: what build_model lists for a
// non-terminal state.
struct ObservationShare {
  Observation observation;
  mpq_class p;
};
std::vector<ObservationShare> observation_distribution(const std::vector<Site>& sites, const Noise& noise);

}  // namespace mrsc::construction
