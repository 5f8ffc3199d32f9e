// The formalism of Chapter 3 as plain data: world W (O and P), task DAG T, and the controller.
// Algorithms live elsewhere; this file only holds what the model file says, with names resolved to ids.
#pragma once

#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/model/Population.hpp"
#include "mrsc/model/Probability.hpp"
#include "mrsc/model/SourceLoc.hpp"
#include "mrsc/model/SymbolTable.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace mrsc {

using StateId = int;    // a task state (vertex of the task DAG), World::states
using ObsId = int;      // an observation x, World::observations
using ActionId = int;   // an action a, World::actions
using IStateId = int;   // an internal state value m, Controller::istates
using MessageId = int;  // a communication message c, Controller::messages

inline constexpr IStateId kAnyIState = -1;  // "*" in rules
inline constexpr int kMaxMessages = 64;     // Cr is a 64-bit set in the engines

// ---- World (Section 3.2) ---------------------------------------------------------------------

// What an action does to the world: unlisted actions follow World::unlisted.
enum class UnlistedPolicy { Fail, Stay };

struct Outcome {
  enum class Kind { Task, Fail, Stay };
  Kind kind = Kind::Stay;
  StateId target = -1;  // for Kind::Task
  Probability p;
  SourceLoc loc;
};

// P(s, a, .) for one listed action a of one state s.
struct ActionEffect {
  ActionId action = -1;
  std::vector<Outcome> outcomes;  // probabilities sum to 1
  SourceLoc loc;
};

struct ObservationWeight {
  ObsId obs = -1;
  Probability p;
  SourceLoc loc;
};

// O(s, x), Eq. 3.2: for each task state, the observations it can give and their probabilities.
// The rest, 1 - sum, is "nothing observed" (written ⊥ in docs/semantics.md).
struct ObservationFunction {
  std::vector<std::vector<ObservationWeight>> by_state;  // indexed by StateId; empty for terminals

  const std::vector<ObservationWeight>& of(StateId s) const { return by_state.at(static_cast<std::size_t>(s)); }
  double probability(StateId s, ObsId x) const;
  Probability probability_exact(StateId s, ObsId x) const;
  Probability nothing(StateId s) const;  // probability of observing nothing, exact
};

// P(s, a, s'), Eq. 3.3: the listed outcome distributions; anything unlisted follows `unlisted`.
struct TransitionFunction {
  UnlistedPolicy unlisted = UnlistedPolicy::Fail;
  std::vector<std::vector<ActionEffect>> by_state;  // indexed by StateId; empty for terminals

  // The listed effect of a in s, or nullptr when s does not list a.
  const ActionEffect* find(StateId s, ActionId a) const;
};

// An action that a robot can do only on a given observation (a placement relative to the pair of
// bricks it sees, Section 5.1.2.4).
struct ActionSpec {
  std::optional<ObsId> trigger;
  SourceLoc loc;
};

struct World {
  SymbolTable states;        // every task state: the keys of world.states, then the terminal states
  SymbolTable observations;  // every observation named anywhere in the file
  SymbolTable actions;       // every action named anywhere in the file
  ObservationFunction O;
  TransitionFunction P;
  std::vector<ActionSpec> action_specs;  // indexed by ActionId
  std::vector<SourceLoc> state_loc;      // where each state was declared
};

// ---- Task (Section 3.3) ----------------------------------------------------------------------

struct TaskEdge {
  StateId from = -1, to = -1;
  SourceLoc loc;
};

struct TaskDag {
  StateId start = -1;
  std::vector<StateId> terminals;  // in file order
  std::vector<TaskEdge> edges;     // E_T, in file order

  // Derived by finalize(): indexed by StateId.
  std::vector<char> terminal;                  // 1 if terminal
  std::vector<std::vector<StateId>> children;  // in edge order

  void finalize(int state_count);
  bool is_terminal(StateId s) const { return terminal.at(static_cast<std::size_t>(s)) != 0; }
  bool is_edge(StateId u, StateId v) const;
};

// ---- Robot controller (Section 3.4.3), rules evaluated in order with fall-through --------------

// IState(m, x, m') = p: a robot in m that observes x moves to m' with probability p.
struct IStateRule {
  IStateId in = kAnyIState;  // m, or kAnyIState for "*"
  ObsId on = -1;             // x
  IStateId to = -1;          // m'
  Probability p = Probability::one();
  SourceLoc loc;
};

// Comm(x, c) = p: a robot that observes x sends c with probability p.
struct CommRule {
  ObsId on = -1;
  MessageId send = -1;
  Probability p = Probability::one();
  SourceLoc loc;
};

// Act(x, m, {c...}, a) = p: a robot that observes x, is in m (after its IState update) and
// receives every listed message does a with probability p.
struct ActRule {
  ObsId on = -1;
  IStateId in = kAnyIState;
  std::vector<MessageId> needs;  // sorted, no duplicates; empty means "{}", no message required
  ActionId action = -1;
  Probability p = Probability::one();
  SourceLoc loc;
};

struct Controller {
  SymbolTable istates;   // internal state values M, the initial one first
  SymbolTable messages;  // messages C
  IStateId initial = 0;
  std::optional<ControllerClass> declared;  // the file's `class`, if given
  SourceLoc declared_loc;
  std::vector<IStateRule> istate;
  std::vector<CommRule> comm;
  std::vector<ActRule> act;
  SourceLoc loc;
};

// ---- Named parameters (docs/model-format.md, "Parameters") ------------------------------------

// A named parameter of the model file: `misread: 0.115` or `misread: {value: 0.115, range: [0.1, 0.13]}`.
// Probabilities written as expressions over parameters (Probability::expression) hold their value at
// `value`, the current point (Parameters.hpp: set_parameter_values); `nominal` is what the file says.
struct Parameter {
  std::string name;
  mpq_class nominal;
  std::optional<mpq_class> low, high;  // the declared range, both or neither
  SourceLoc loc;
  mpq_class value;  // the current value: nominal unless --param / set_parameter_values changed it
};

// ---- The whole model file ----------------------------------------------------------------------

struct Model {
  std::string file;  // where it was read from ("" when built in code)
  std::string name;
  int robots = 1;    // N
  SourceLoc robots_loc;
  // The symbol tables of `world` name the states, observations and actions of both kinds of world;
  // its O and P tables are a task-graph world's. A population world (Section 5.2) is `population`.
  World world;
  std::optional<Population> population;
  TaskDag task;
  std::optional<long> horizon;  // task.horizon: rounds for "done within K rounds", when the file gives one
  SourceLoc horizon_loc;
  std::optional<Controller> controller;
  std::vector<Parameter> parameters;  // in declaration order; a parameter's index is its id in Expression

  int state_count() const { return world.states.size(); }
  const std::string& state_name(StateId s) const { return world.states.name(s); }
  const std::string& obs_name(ObsId x) const { return world.observations.name(x); }
  const std::string& action_name(ActionId a) const { return world.actions.name(a); }
};

}  // namespace mrsc
