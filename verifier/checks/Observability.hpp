// What the robots can tell apart: observation sets, fundamentally unobservable states (Section
// 4.2.4.2), identical observation distributions, total-variation distances, and X_c of Fig. 4.6.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/checks/Finding.hpp"

#include <gmpxx.h>

#include <optional>
#include <vector>

namespace mrsc {

// {x : O(s, x) > 0} for every task state (indexed by StateId, ascending ObsId; empty for terminals).
std::vector<std::vector<ObsId>> observation_sets(const Model& model);

// X_c(s) of Fig. 4.6, lines 3-7: the observations with O(s, x) > 0 and O(s', x) = 0 for every other
// task state s' (indexed by StateId, ascending ObsId).
std::vector<std::vector<ObsId>> unique_observations(const Model& model);

// Fundamentally unobservable states, grouped so that the report stays linear in the states: the states
// that share one non-empty observation set, and the states whose sets strictly contain it. A group is
// reported when it has two or more states or some superset.
struct UnobservableGroup {
  std::vector<StateId> states;     // sharing the observation set, in file order
  std::vector<StateId> supersets;  // whose set strictly contains it, in file order, at most kMaxSupersets
  std::size_t more_supersets = 0;  // such states not listed
  static constexpr std::size_t kMaxSupersets = 1000;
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
  std::vector<UnobservableGroup> unobservable;    // among states with a non-empty observation set
  std::vector<std::vector<StateId>> identical;    // groups (two or more) with identical distributions
  std::optional<ObservationDistance> closest;     // the smallest distance between two non-terminal states
  // Why `closest` is absent although there are two states: every pair of distinct distributions is
  // compared, which is quadratic, so beyond kMaxClosestStates of them it is not computed.
  std::string closest_skipped;
  static constexpr std::size_t kMaxClosestStates = 5000;
};

ObservabilityReport observability(const Model& model);

// The distance between two non-terminal states' observation distributions, exactly.
ObservationDistance observation_distance(const Model& model, StateId a, StateId b);

// The findings of issue section 1: blind-state and unobservable-state (warnings), identical-observations
// (warning), observation-distance (note). Every state is considered, reachable or not: V_T of the paper.
std::vector<Finding> check_observability(const Model& model, const ObservabilityReport& report);
std::vector<Finding> check_observability(const Model& model);

}  // namespace mrsc
