// Troublesome perceptual aliasing (Sections 4.2.2.3, 4.2.3.3): an Act rule whose (x, a) is correct in
// one task state but that can also fire in another where a is not correct, and what guards it.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"

#include <vector>

namespace mrsc {

// One Act rule that matches in a state where its action is wrong.
struct AliasingCase {
  int rule = -1;  // index into controller.act
  ObsId obs = -1;
  ActionId action = -1;
  StateId wrong_state = -1;             // s_i: x occurs there and a is not correct there
  std::vector<StateId> correct_states;  // s_j: a rule on x doing a fires there and a is correct there;
                                        // empty: the rule is wrong wherever it fires ("wrong-action")
  bool can_fail = false;                // doing a in s_i can end the trial in failure (else it only stays)

  // Guards. Internal state: the rule names one (not "*"); it holds when no robot that observes x in
  // s_i can be in that internal state when it acts. Messages: the rule needs some; they hold when they
  // cannot all be received in s_i (one is never sent there, or there are too few robots to send them).
  bool istate_guard = false;
  bool istate_holds = false;
  bool istate_exact = false;               // decided on the exact chain (else by the static analysis)
  bool istate_lumped = false;              // undecided: the chain counts that state with others that act alike
  std::vector<MessageId> unsendable;       // needed messages no Comm rule can send in s_i
  bool messages_hold = false;

  bool guarded() const { return istate_holds || messages_hold; }
};

struct AliasingReport {
  std::vector<AliasingCase> cases;  // in rule order, then state order
  // Perceptual aliasing that does no harm: (x, {s, t}) with x occurring in both reachable states and
  // no case above on x between them.
  int harmless = 0;
};

// The internal states held at the start of a round in each task state, read off the exact chain's
// reachable count vectors ([s][m]): 1 held, 2 maybe held (a member of a lumped class that is held,
// IStateLumping.hpp), 0 never.
std::vector<std::vector<char>> chain_round_start_istates(const Model& model, const AbsorbingChain<double>& chain);

// The internal states a robot that starts the round in one of `round_start` and observes x can be in
// after its IState update (semantics.md, step 2: the first matching rule with p > 0 may fire; the old
// state is kept unless a matching rule with p = 1 comes first).
std::vector<char> istates_after_update(const Controller& c, const std::vector<char>& round_start, ObsId x);

// chain_start: chain_round_start_istates() when the chain was built, or nullptr (static analysis only).
AliasingReport find_aliasing(const Model& model, const ControllerReach& reach,
                             const std::vector<std::vector<char>>* chain_start);

// Doing a in s can end the trial in failure: unlisted under `unlisted: fail`, or a listed outcome to
// fail or to a task state that is not a child of s.
bool action_can_fail(const Model& model, StateId s, ActionId a);

}  // namespace mrsc
