// A static over-approximation of what a controller can do in each task state: reachable task states,
// internal states a robot can hold, messages that can be sent, and where each rule can fire.
#pragma once

#include "mrsc/model/Model.hpp"

#include <vector>

namespace mrsc {

// Why a rule can never fire; the first condition that fails, in this order.
enum class NeverFires {
  No,                     // it can fire in some task state
  ZeroProbability,        // p = 0
  Shadowed,               // an earlier rule of the same list with p = 1 matches whenever it matches
  ObservationNeverOccurs, // O(s, x) = 0 in every task state reachable from the start
  IStateNeverHeld,        // no robot can be in its internal state in a state where x occurs
  MessageNeverSent,       // (Act) a needed message is never sent in any state where it could fire
  TooFewRobots,           // (Act) the needed messages need more senders than there are robots
};

struct RuleReach {
  std::vector<std::vector<char>> fires_in;  // [rule][s]: the rule can fire in task state s
  std::vector<NeverFires> never;            // per rule
  std::vector<int> shadowed_by;             // per rule: the earlier rule that always fires first, or -1
};

// Everything is a sound over-approximation computed from the model alone ("can" means "is not ruled
// out"), so "cannot" is definite. In particular:
//  - task_reachable follows task edges from the start;
//  - held[s] is the internal states a robot can be in when it acts in s: at the start of a round in s
//    it can hold the initial state (s = start) or anything held in a state the task came from (the
//    parents of s with one robot; any ancestor with several, since one round can cross several edges,
//    which is the same set: what a parent holds includes what its own ancestors hold), closed under
//    the IState rules that can fire on an observation of s;
//  - sendable[s] is the messages of Comm rules that can fire on an observation of s.
struct ControllerReach {
  std::vector<char> task_reachable;          // [s]
  std::vector<std::vector<char>> held;       // [s][m]
  std::vector<char> istate_held;             // [m]: held in some reachable state
  std::vector<std::vector<char>> sendable;   // [s][c]
  RuleReach istate, comm, act;
  std::vector<std::vector<char>> choosable;  // [s][a]: some Act rule that can fire in s does a
  // [s][a]: a is choosable in some reachable proper ancestor of s (an action chosen there can be applied
  // in s in the middle of a round). One pass in topological order: ancestor lists would be quadratic.
  std::vector<std::vector<char>> ancestor_choosable;
};

// Requires model.controller. Uses model.robots for the message-count condition of Act rules.
ControllerReach controller_reach(const Model& model);

// The index of the earlier rule that always fires first when `rule` matches (it matches whenever
// `rule` does and has p = 1), or -1. Act: same observation, internal state "*" or the same, needs a
// subset; IState: same observation, "*" or the same internal state; Comm: same observation.
int shadowing_istate_rule(const Controller& c, int rule);
int shadowing_comm_rule(const Controller& c, int rule);
int shadowing_act_rule(const Controller& c, int rule);

// The messages a robot observing x in s can send itself (Comm rules on x that can fire in s).
std::vector<MessageId> own_messages(const Model& model, const ControllerReach& reach, StateId s, ObsId x);

// Whether the messages `needs` can all be received by a robot observing x in s with model.robots
// robots: every one sendable in s, and enough senders (each robot sends at most one message a round;
// the acting robot itself sends at most one of them, on x).
bool messages_receivable(const Model& model, const ControllerReach& reach, StateId s, ObsId x, const std::vector<MessageId>& needs);

// Whether an action is correct in s: P(s, a, v) > 0 for a child v of s (Sections 4.2.2.3, 4.2.4.2).
bool action_correct(const Model& model, StateId s, ActionId a);

}  // namespace mrsc
