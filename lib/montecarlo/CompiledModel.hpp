// The model pre-indexed for the Monte Carlo inner loop: flat arrays, rules grouped by observation,
// outcome codes resolved against the task DAG, messages as bits. Built once per run; read-only after.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace mrsc::mc {

// What one applied action does to the current task state (docs/semantics.md, step 5), resolved at
// compile time: a task state id >= 0 is a move along an edge of E_T; the rest are these codes.
inline constexpr std::int32_t kOutcomeStay = -1;  // `stay`, the state itself, or unlisted under `stay`
inline constexpr std::int32_t kOutcomeFail = -2;  // `fail`, a non-edge target, or unlisted under `fail`
inline constexpr std::int32_t kNoObservation = -1;  // ⊥

struct CompiledModel {
  // One cell of a Walker/Vose alias table over the observations of a state, ⊥ included.
  struct AliasCell {
    double threshold = 1.0;  // keep `own` when the fractional draw is below this
    std::int32_t own = kNoObservation;
    std::int32_t alias = kNoObservation;
  };
  struct IStateStep {  // IState(in, x, to) = p, for the x it is filed under
    std::int32_t in;   // kAnyIState for "*"
    std::int32_t to;
    double p;
  };
  struct CommStep {
    std::uint64_t bit;  // 1 << message
    double p;
  };
  struct ActStep {
    std::int32_t in;
    std::int32_t action;
    std::uint64_t needs;  // every message the rule needs, as bits
    double p;
  };
  struct OutcomeStep {
    double cumulative;  // draw u < cumulative selects this step; the last step has +infinity
    std::int32_t code;  // a task state, kOutcomeStay or kOutcomeFail
  };
  struct Effect {        // P(s, a, .) for one listed action of one state
    std::int32_t action;
    std::uint32_t begin, end;  // into outcomes
  };

  // The world functions (lib/world). A task-graph world is compiled into the tables below; where the
  // roles matter (a population world) the trial runner asks the world each round (Trial.cpp).
  std::shared_ptr<const WorldFunctions> world;
  bool roles_matter = false;
  int roles = 1;
  std::vector<std::uint32_t> initial_roles;  // robots per role at the start of a trial

  int robots = 1;
  int state_count = 0;
  int observation_count = 0;
  StateId start = 0;
  IStateId initial_istate = 0;
  std::vector<std::int32_t> unlisted_code;  // by state: what an action the state does not list does
  // True when no Act rule needs a message: Comm then cannot influence anything, and a robot's whole
  // round (observe, update, act) can run in one pass without waiting for everyone's messages.
  bool messages_matter = false;

  // A task-graph world where no Act rule needs a message: a robot's whole round (observe, IState,
  // Act; Comm cannot matter) folded into one distribution over (new internal state, action) per
  // (task state, internal state), drawn with one uniform (docs/semantics.md, "Monte Carlo draws").
  struct RoundOutcome {
    std::int32_t next;    // the internal state after step 2
    std::int32_t action;  // the action of step 4, or -1 for the competency action
  };
  bool folded = false;
  int istate_count = 1;
  std::vector<AliasCell> round_alias;         // the cells of (s, m): round_alias[round_begin[s * M + m] ..]
  std::vector<std::uint32_t> round_begin;     // size state_count * M + 1
  std::vector<RoundOutcome> round_outcomes;   // what a cell's own/alias index stands for

  std::vector<char> terminal;  // by state
  // By state: 1 when no action any robot could ever take there changes the task state (every rule
  // that could fire there leads to `stay`). A trial there never ends: it times out, whatever happens.
  std::vector<char> dead;

  // Task-graph worlds only (empty where the roles matter):
  std::vector<AliasCell> alias;           // the cells of state s are alias[alias_begin[s] .. alias_begin[s + 1])
  std::vector<std::uint32_t> alias_begin;  // size state_count + 1

  std::vector<IStateStep> istate;  // the IState rules on x, in file order: istate[istate_begin[x] ..]
  std::vector<std::uint32_t> istate_begin;
  std::vector<CommStep> comm;
  std::vector<std::uint32_t> comm_begin;
  std::vector<ActStep> act;
  std::vector<std::uint32_t> act_begin;

  std::vector<Effect> effects;  // by state, sorted by action: effects[effects_begin[s] ..]
  std::vector<std::uint32_t> effects_begin;
  std::vector<OutcomeStep> outcomes;
};

// Vose's alias method: appends the cells of an O(1) sampler of `values` with `weights` to `out`.
void build_alias(const std::vector<double>& weights, const std::vector<std::int32_t>& values, std::vector<CompiledModel::AliasCell>& out);

// Validates what the engine relies on (a controller, ids in range, at most kMaxMessages messages)
// and throws InputError naming the problem. Rules with p = 0 and outcomes with p = 0 are dropped:
// they can never happen.
CompiledModel compile(const Model& model);

}  // namespace mrsc::mc
