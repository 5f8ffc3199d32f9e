// Steps 1-4 of docs/semantics.md for ONE robot: the probability of each (new internal state,
// act type, relevant message sent), given its observation context, internal state m and the
// round's message set Cr = S. Observations come from the world functions (lib/world).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/util/FlatKeyMap.hpp"
#include "mrsc/verifier/chain/ActTypes.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace mrsc {

inline constexpr int kNoAct = -1;      // competency action: no effect on the world
inline constexpr int kNoMessage = -1;  // no relevant message sent

// One outcome class of one robot's round. `act` is an act type (ActTypes.hpp); `message` is a local
// index into TaskStateRules::relevant.
template <class Scalar>
struct RobotOutcome {
  IStateId next = 0;
  int act = kNoAct;
  int message = kNoMessage;
  Scalar p{};
};

// The messages that can matter in one task state s: those some Act rule on an observation possible
// in s needs AND some Comm rule can send on one. Only they can change what a robot does (semantics
// step 4); any other message is as good as none. Local index i <-> global id relevant[i].
// Messages a query asks about with sent(c) are relevant too wherever a Comm rule can send them: the
// round is then split by whether they were sent (tracked_bit: local index -> bit of the chain's
// `sent` mask, or -1), which changes no probability, only how finely the round is told apart.
struct TaskStateRules {
  std::vector<MessageId> relevant;
  std::vector<int> local_of_message;  // global id -> local index or -1
  std::vector<int> tracked_bit;       // local index -> bit in the round's sent mask, or -1
};

// Which rule probabilities are parameters of a gradient (Dual.hpp): index -> parameter or -1.
struct RuleParameters {
  std::vector<int> istate, comm, act;
  int count = 0;
};

// Per-robot outcome distributions, cached per (observation context, internal state, message set S).
template <class Scalar>
class RobotOutcomes {
public:
  RobotOutcomes(const Model& model, const WorldFunctions& world, ActTypes& types, const RuleParameters* parameters = nullptr);

  const TaskStateRules& rules(StateId s);

  // Messages to record as sent (bit i of a round's sent mask is tracked[i]); before the first rules().
  void track_messages(std::vector<MessageId> tracked) { tracked_ = std::move(tracked); }

  // The observation context of a robot of role `own` when the task is in s and the role counts are
  // `roles`: what it observes depends on nothing else. In a task-graph world the context is s.
  int context(StateId s, const std::uint32_t* roles, RoleId own);

  // The outcome distribution of a robot in internal state m in context `ctx` when the round's set of
  // relevant messages is exactly S (a bit set over rules(s).relevant). Outcomes whose message is
  // relevant but not in S are left out (they contradict Cr = S), so the total is P(sent ⊆ S).
  const std::vector<RobotOutcome<Scalar>>& outcomes(int ctx, IStateId m, std::uint32_t S);

private:
  struct Observation {
    ObsId x = -1;
    Scalar p{};
  };
  struct Context {
    StateId s = -1;
    RoleId own = 0;
    std::vector<Observation> observations;  // those with positive probability
    Scalar nothing{};                       // probability of observing nothing
  };
  struct RulesOn {  // the rules matching one observation x, in file order
    std::vector<int> istate, comm, act;
  };

  Scalar rule_p(const Probability& p, const std::vector<int> RuleParameters::*list, int index) const {
    if (!parameters_) return prob<Scalar>(p);
    const auto& l = parameters_->*list;
    int k = static_cast<std::size_t>(index) < l.size() ? l[static_cast<std::size_t>(index)] : -1;
    return seeded<Scalar>(p, k, parameters_->count);
  }
  const Context& make_context(StateId s, const std::uint32_t* roles, RoleId own);
  bool no_effect(StateId s, RoleId own, ActionId a);

  const Model& model_;
  const WorldFunctions& world_;
  ActTypes& types_;
  const RuleParameters* parameters_;
  std::vector<MessageId> tracked_;
  std::vector<RulesOn> rules_on_;  // by ObsId
  std::vector<std::unique_ptr<TaskStateRules>> rules_;
  std::vector<Context> contexts_;
  FlatKeyMap<int> context_index_;  // [s, own, roles...] -> context + 1 (worlds whose roles matter)
  std::vector<std::uint32_t> key_;
  std::unordered_map<std::uint64_t, bool> no_effect_;
  std::unordered_map<std::uint64_t, std::vector<RobotOutcome<Scalar>>> cache_;
};

}  // namespace mrsc
