// The world W of Section 3.2 as the round of docs/semantics.md consults it: what a robot observes
// (step 1, O) and what an applied action does (step 5, P). One interface, one kind of world per file.
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

// The part of a robot that belongs to the world: the puck type it forages in a population world
// (Section 5.2.1.1). A task-graph world has one role, which nothing reads or changes.
using RoleId = int;

// One observation a robot can make and its probability; "nothing observed" (⊥) takes the rest.
// Number is Probability (exact, for the rational engines and the checks) or double (fast paths).
template <class Number>
struct ObservationChance {
  ObsId obs = -1;
  Number p{};
};

// What one applied action does, with the task's verdict already applied (semantics.md, step 5).
template <class Number>
struct ActionOutcome {
  enum class Kind { Stay, Move, Success, Failure };
  Kind kind = Kind::Stay;
  StateId task = -1;  // Move and Success: the task state entered
  RoleId role = 0;    // the acting robot's role afterwards
  Number p{};
};

// A configuration of the world as the functions below read it: the task state and the number of
// robots holding each role (role_count() entries, summing to N).
class WorldFunctions {
public:
  virtual ~WorldFunctions() = default;

  // ---- roles ----------------------------------------------------------------------------------
  virtual int role_count() const = 0;
  virtual const std::string& role_name(RoleId r) const = 0;
  // How many robots hold each role when a trial starts.
  virtual std::vector<std::uint32_t> initial_roles() const = 0;
  // True when observations read the roles or actions change them: the engines must then carry the
  // role counts in their state. False for a task-graph world, whose every function reads s alone.
  virtual bool roles_matter() const = 0;

  // ---- O: step 1 ------------------------------------------------------------------------------
  // The observations of one robot of role `own` in task state s with role counts `roles`, those with
  // positive probability, in a fixed order; ⊥ has probability 1 minus their sum (at least 0).
  virtual void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<Probability>>& out) const = 0;
  virtual void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const;
  // Every observation that can have positive probability while the task is in s (a superset is
  // allowed: it only costs the engines time).
  virtual const std::vector<ObsId>& possible_observations(StateId s) const = 0;

  // ---- P: step 5 ------------------------------------------------------------------------------
  // One action a applied by a robot of role `own` in (s, roles): the outcomes with positive
  // probability, in the order the model states them (the Monte Carlo engine draws in this order).
  virtual void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const = 0;
  virtual void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const;
  // When applying a (by a robot of role `own`) changes nothing with a probability q that does not
  // depend on the configuration (a switch that does not take effect), q; apply() then lists that
  // outcome last, as a Stay keeping the robot's role. The exact engine folds it into the robot's
  // competency action (docs/exact-analysis.md); nullopt when there is no such outcome.
  virtual std::optional<Probability> idle_probability(RoleId own, ActionId a) const {
    (void)own;
    (void)a;
    return std::nullopt;
  }
  // The actions whose effect in s the world gives one by one (a task-graph state's listed actions);
  // every other action has the same effect as any unlisted one (the `unlisted` policy). Engines
  // use this to keep sparse tables.
  virtual const std::vector<ActionId>& listed_actions(StateId s) const = 0;
  // True when a applied by a robot of role `own` changes nothing, with certainty, in s and in every
  // task state a round from s can lead to: it is then as good as a competency action there.
  virtual bool inert(StateId s, RoleId own, ActionId a) const = 0;

  // ---- for the design checks ------------------------------------------------------------------
  // The observation distribution that characterises task state s: O(s, .) in a task-graph world; in
  // a population world that of a robot drawn at random when the allocation is s's target.
  virtual std::vector<ObservationChance<Probability>> observation_profile(StateId s) const = 0;
};

// The one place that builds the world functions of a model: a task-graph world, or a population
// world (docs/model-format.md). The model must outlive the result. Throws InputError when the model
// cannot be run as it stands (a population target that N robots cannot reach, ...).
std::unique_ptr<WorldFunctions> make_world(const Model& model);

}  // namespace mrsc
