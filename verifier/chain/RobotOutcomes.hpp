// Steps 1-4 of docs/semantics.md for ONE robot: the probability of each (new internal state,
// act type, relevant message sent), given its internal state m and the round's message set Cr = S.
#pragma once

#include "model/Model.hpp"
#include "verifier/chain/Scalar.hpp"

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace mrsc {

inline constexpr int kNoAct = -1;      // competency action: no effect on the world
inline constexpr int kNoMessage = -1;  // no relevant message sent

// One outcome class of one robot's round. `act` is an act type: the action id, or the Act rule
// index when rules are tracked (--explain). `message` is a local index into TaskStateRules::relevant.
template <class Scalar>
struct RobotOutcome {
  IStateId next = 0;
  int act = kNoAct;
  int message = kNoMessage;
  Scalar p{};
};

// The rules of the controller that can matter in one task state s, precomputed once per s.
template <class Scalar>
struct TaskStateRules {
  struct Observation {
    ObsId x = -1;
    Scalar p{};
    std::vector<int> istate, comm, act;  // indices of the rules matching x, in file order
  };
  std::vector<Observation> observations;  // those with O(s, x) > 0
  Scalar nothing{};                       // probability of observing nothing
  // Relevant messages: those some Act rule on an observation of s needs AND some Comm rule can send
  // on an observation of s. Only they can change what a robot does (semantics step 4); any other
  // message is as good as none. Local index i <-> global id relevant[i].
  std::vector<MessageId> relevant;
  std::vector<int> local_of_message;  // global id -> local index or -1
};

// Which rule probabilities are parameters of a gradient (Dual.hpp): index -> parameter or -1.
struct RuleParameters {
  std::vector<int> istate, comm, act;
  int count = 0;
};

// Per-robot outcome distributions, cached per (task state, internal state, message set S).
template <class Scalar>
class RobotOutcomes {
public:
  // track_rules: act types are Act rule indices instead of action ids (for failure attribution).
  RobotOutcomes(const Model& model, bool track_rules, const RuleParameters* parameters = nullptr);

  const TaskStateRules<Scalar>& rules(StateId s);

  // The outcome distribution of a robot in internal state m in task state s when the round's set of
  // relevant messages is exactly S (a bit set over rules(s).relevant). Outcomes whose message is
  // relevant but not in S are left out (they contradict Cr = S), so the total is P(sent ⊆ S).
  const std::vector<RobotOutcome<Scalar>>& outcomes(StateId s, IStateId m, std::uint32_t S);

  // The action an act type stands for.
  ActionId action_of(int act) const { return track_rules_ ? model_.controller->act[static_cast<std::size_t>(act)].action : act; }
  int act_type_count() const;

private:
  Scalar rule_p(const Probability& p, const std::vector<int> RuleParameters::*list, int index) const {
    if (!parameters_) return prob<Scalar>(p);
    const auto& l = parameters_->*list;
    int k = static_cast<std::size_t>(index) < l.size() ? l[static_cast<std::size_t>(index)] : -1;
    return seeded<Scalar>(p, k, parameters_->count);
  }

  // True when action a leaves the task state unchanged with probability 1 in s and in every task
  // state a round from s can move to (s's descendants): it is then a competency action here.
  bool no_effect(StateId s, ActionId a);

  const Model& model_;
  bool track_rules_;
  const RuleParameters* parameters_;
  std::unordered_map<std::uint64_t, bool> no_effect_;
  std::vector<std::unique_ptr<TaskStateRules<Scalar>>> rules_;
  std::unordered_map<std::uint64_t, std::vector<RobotOutcome<Scalar>>> cache_;
};

}  // namespace mrsc
