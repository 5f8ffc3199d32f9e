// Small random valid models for property tests (engines against the brute force), reproducible by
// seed, and the list of semantic features a model exercises (so tests can show coverage).
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstdint>
#include <set>
#include <string_view>
#include <vector>

namespace mrsc::test {

struct RandomModelOptions {
  int robots = 0;           // N; 0: drawn from 1..4
  int min_task_states = 3;  // terminals included
  int max_task_states = 6;
  int max_istates = 3;      // internal state values; at most 2 are drawn when N = 4 (brute-force size)
  int max_messages = 3;
  int max_observations = 4; // observations per task state (plus one private to a dead state, if any)
  int max_actions = 3;
};

// The same seed and options give the same model, on every platform (own generator, no std::
// distributions). The model satisfies every rule the reader enforces (see RandomModel.cpp).
Model random_model(std::uint64_t seed, const RandomModelOptions& options = {});

enum class Feature {
  Robots1, Robots2, Robots3, Robots4,
  InternalState,          // an IState rule with p > 0
  IStateWildcard,         // an IState rule on "*"
  ActOnInternalState,     // an Act rule that names an internal state
  Communication,          // a Comm rule with p > 0
  SeveralMessagesNeeded,  // an Act rule that needs two or more messages
  ProbabilisticRule,      // a rule with 0 < p < 1
  FallThrough,            // two rules of one list that can match together, the first with 0 < p < 1
  NeverFiringRule,        // a rule with p = 0
  NothingObserved,        // a non-terminal state with Σₓ O(s, x) < 1 (⊥ possible)
  SharedObservation,      // an observation given by two task states (perceptual aliasing)
  BranchingTask,          // a task state with two or more children
  SeveralTerminals,
  ProbabilisticOutcome,   // a listed distribution with two or more outcomes
  StayOutcome,            // a listed outcome `stay`
  SelfOutcome,            // a listed outcome to the state itself
  FailOutcome,            // a listed outcome `fail`
  NonEdgeOutcome,         // a listed outcome to another task state that is not a child
  UnlistedFail,
  UnlistedStay,
  PartialListing,         // an action listed in one non-terminal state and not in another
  DeadState,              // a non-terminal state where no Act rule with p > 0 can match
};

std::string_view feature_name(Feature f);
const std::vector<Feature>& all_features();
std::set<Feature> model_features(const Model& model);

}  // namespace mrsc::test
