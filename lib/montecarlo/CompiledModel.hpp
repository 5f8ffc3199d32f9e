// The model pre-indexed for the Monte Carlo inner loop: flat arrays, rules grouped by observation,
// outcome codes resolved against the task DAG, messages as bits. Built once per run; read-only after.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/montecarlo/Alias.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <algorithm>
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
  using AliasCell = mc::AliasCell;  // a cell of a Walker/Vose alias table (Alias.hpp)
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
  struct Effect {  // P(s, a, .) for one action of one state: an alias table over outcome codes
    std::int32_t action;
    std::uint32_t first, count;  // the cells outcome_alias[first .. first + count)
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
  // True when no Act rule needs a message: Comm then cannot influence anything, and a robot's whole
  // round (observe, update, act) can run in one pass without waiting for everyone's messages.
  bool messages_matter = false;

  // A task-graph world (lib/montecarlo/RoundFold.cpp): a robot's steps 1-3 of a round, and step 4
  // where no Act rule that could fire needs a message, folded into one distribution per (task state,
  // internal state), drawn with one word (docs/semantics.md, "Monte Carlo draws").
  struct RoundOutcome {
    std::uint64_t bit;    // the message sent in step 3, as a bit; 0 for none (or when no rule reads it)
    std::int32_t next;    // the internal state after step 2
    std::int32_t act;     // step 4: an action >= 0, kIdle, or kDeferred - k: context k needs Cr
  };
  static constexpr std::int32_t kIdle = -1;      // the competency action
  static constexpr std::int32_t kDeferred = -2;  // act <= kDeferred: drawn once Cr is known
  bool folded = false;
  int istate_count = 1;
  std::vector<AliasCell> round_alias;         // the cells of (s, m): round_alias[round_begin[s * M + m] ..]
  std::vector<std::uint32_t> round_begin;     // size state_count * M + 1
  std::vector<RoundOutcome> round_outcomes;   // what a cell's own/alias index stands for
  // The (observation, internal state after step 2) pairs whose action depends on Cr, by context
  // number; their tables per Cr are built by ActTables.
  struct Context {
    std::int32_t x, m;
  };
  std::vector<Context> deferred;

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

  // Step 5. The listed actions of state s, sorted by action: effects[effects_begin[s] ..
  // effects_begin[s + 1]); what every other action does there: effects[unlisted_effect[s]].
  std::vector<Effect> effects;
  std::vector<std::uint32_t> effects_begin;
  std::vector<std::uint32_t> unlisted_effect;
  std::vector<AliasCell> outcome_alias;  // values are outcome codes
  // The effect of (s, a) at effect_index[s * action_count + a], so that step 5 needs no search;
  // empty when that table would be too large (then a binary search over the listed actions).
  int action_count = 0;
  std::vector<std::uint32_t> effect_index;
  // The effect of action a in state s.
  const Effect& effect(StateId s, std::int32_t a) const;
};

// Validates what the engine relies on (a controller, ids in range, at most kMaxMessages messages)
// and throws InputError naming the problem. Rules with p = 0 and outcomes with p = 0 are dropped:
// they can never happen.
CompiledModel compile(const Model& model);

inline const CompiledModel::Effect& CompiledModel::effect(StateId s, std::int32_t a) const {
  if (!effect_index.empty())
    return effects[effect_index[static_cast<std::size_t>(s) * static_cast<std::size_t>(action_count) + static_cast<std::size_t>(a)]];
  const auto* begin = effects.data() + effects_begin[static_cast<std::size_t>(s)];
  const auto* end = effects.data() + effects_begin[static_cast<std::size_t>(s) + 1];
  const auto* e = std::lower_bound(begin, end, a, [](const Effect& eff, std::int32_t v) { return eff.action < v; });
  return e != end && e->action == a ? *e : effects[unlisted_effect[static_cast<std::size_t>(s)]];
}

}  // namespace mrsc::mc
