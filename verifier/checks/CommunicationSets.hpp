// Step 2 of Fig. 4.6 (Section 4.2.4.2): per task state the sets X_c, X_a and X_m that decide where a
// DAct-NoIS-Comm controller needs a message, and the Fig. 4.4 baseline action rules they start from.
#pragma once

#include "mrsc/model/Model.hpp"

#include <vector>

namespace mrsc {

// The DAct-NoIS-NoComm baseline of Fig. 4.4, lines 11-13: for every task edge (u, v) in file order,
// every x with O(u, x) > 0 (in u's listing order) and every action a that u lists with P(u, a, v) > 0
// and that a robot observing x can do (a has no trigger, or its trigger is x), the rule
// Act(x, *, {}, a) = 1; each (x, a) once. (Fig. 4.4 writes {*} for the messages; with no
// communication that is the same as {}.)
std::vector<ActRule> baseline_act_rules(const Model& model);

// The Act rules that define X_a for `mrsc color`: the model's own controller's Act rules with p > 0
// when it has a controller (their internal state and messages are ignored: X_a asks only whether the
// action function maps x to a), else baseline_act_rules().
std::vector<ActRule> action_rules_for_coloring(const Model& model, bool* from_controller = nullptr);

struct StateCommSets {
  std::vector<ObsId> unique;   // X_c(s), lines 3-7: x occurs in s and in no other task state
  std::vector<ObsId> action;   // X_a(s), lines 8-11: x occurs in s and some rule maps x to an a with
                               // P(s, a, v) > 0 for a child v of s
  std::vector<ObsId> message;  // X_m(s), lines 12-16: {} when X_a(s) ⊆ X_c(s), else X_c(s)
};

struct CommunicationPlan {
  std::vector<StateCommSets> by_state;  // indexed by StateId; empty sets for terminal states
  const StateCommSets& of(StateId s) const { return by_state.at(static_cast<std::size_t>(s)); }
};

// Every set in ascending ObsId order (the order of first appearance in the model file).
CommunicationPlan communication_sets(const Model& model, const std::vector<ActRule>& act_rules);

// One observation per state with a non-empty X_m (Fig. 4.6, line 19, "pick x ∈ X_m(s_i)"). In the
// synthesis method the evaluator picks the best; here the pick is deterministic: the x with the
// highest O(s, x), ties broken by name. In state order.
struct PickedObservation {
  StateId state = -1;
  ObsId obs = -1;
};
std::vector<PickedObservation> pick_message_observations(const Model& model, const CommunicationPlan& plan);

// Every observation of every X_m (mrsc color --all), in state order then ObsId order.
std::vector<PickedObservation> all_message_observations(const CommunicationPlan& plan);

}  // namespace mrsc
