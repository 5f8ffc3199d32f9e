// What the robots can tell apart: observation sets, fundamentally unobservable states (Section
// 4.2.4.2), identical observation distributions, total-variation distances, and X_c of Fig. 4.6.
#pragma once

#include "model/Model.hpp"
#include "verifier/checks/Finding.hpp"

#include <gmpxx.h>

#include <optional>
#include <vector>

namespace mrsc {

// {x : O(s, x) > 0} for every task state (indexed by StateId, ascending ObsId; empty for terminals).
std::vector<std::vector<ObsId>> observation_sets(const Model& model);

// X_c(s) of Fig. 4.6, lines 3-7: the observations with O(s, x) > 0 and O(s', x) = 0 for every other
// task state s' (indexed by StateId, ascending ObsId).
std::vector<std::vector<ObsId>> unique_observations(const Model& model);

// s_i's observation set is a subset of s_j's. When the sets are equal the pair is listed once, with
// subset the state that comes first in the file, and equal set.
struct StatePair {
  StateId subset = -1, superset = -1;
  bool equal = false;
};

// The total-variation distance ½ Σ |O(a, x) − O(b, x)| between two states' observation distributions,
// "nothing observed" included as an outcome: 0 when identical, 1 when no observation is shared.
struct ObservationDistance {
  StateId a = -1, b = -1;
  mpq_class exact;
  double value = 0.0;
};

struct ObservabilityReport {
  std::vector<StateId> states;                    // the non-terminal task states, in file order
  std::vector<std::vector<ObsId>> observation_set;  // by StateId, as observation_sets()
  std::vector<std::vector<ObsId>> unique;           // by StateId: X_c, as unique_observations()
  std::vector<StateId> blind;                     // non-terminal states that give no observation at all
  std::vector<StatePair> unobservable;            // among states with a non-empty observation set
  std::vector<std::vector<StateId>> identical;    // groups (two or more) with identical distributions
  std::optional<ObservationDistance> closest;     // the smallest distance between two non-terminal states
};

ObservabilityReport observability(const Model& model);

// The distance between two non-terminal states' observation distributions, exactly.
ObservationDistance observation_distance(const Model& model, StateId a, StateId b);

// The findings of issue section 1: blind-state and unobservable-state (warnings), identical-observations
// (warning), observation-distance (note). Every state is considered, reachable or not: V_T of the paper.
std::vector<Finding> check_observability(const Model& model, const ObservabilityReport& report);
std::vector<Finding> check_observability(const Model& model);

}  // namespace mrsc
