// The population world of the multi-foraging domain (Section 5.2): the world state is the robots'
// allocation over roles; a robot sees a few others and observes the first predicate that holds on
// the shares it sees; an action switches its own role; the task is a DAG of target allocations.
#pragma once

#include "mrsc/world/WorldFunctions.hpp"

namespace mrsc {

class PopulationWorld final : public WorldFunctions {
public:
  // Checks what depends on N (model.robots): the view, every target reachable, the initial
  // allocation; InputError naming file:line otherwise.
  explicit PopulationWorld(const Model& model);

  int role_count() const override { return static_cast<int>(roles_); }
  const std::string& role_name(RoleId r) const override;
  std::vector<std::uint32_t> initial_roles() const override { return initial_; }
  bool roles_matter() const override { return true; }

  using WorldFunctions::apply;
  using WorldFunctions::observe;
  void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<Probability>>& out) const override;
  void observe(StateId s, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const override;
  const std::vector<ObsId>& possible_observations(StateId s) const override;
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const override;
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const override;
  const std::vector<ActionId>& listed_actions(StateId) const override { return switch_actions_; }
  bool inert(StateId s, RoleId own, ActionId a) const override;
  std::optional<Probability> idle_probability(RoleId own, ActionId a) const override;
  std::vector<ObservationChance<Probability>> observation_profile(StateId s) const override;

  // ---- what the population checks and curves need besides ----------------------------------------
  // The allocation (robots per role) that stands for task state s: its target at N, rounded into
  // the tolerance box when the shares are not whole robots.
  const std::vector<std::uint32_t>& nominal(StateId s) const { return nominal_[static_cast<std::size_t>(s)]; }
  bool in_target(StateId s, const std::uint32_t* roles) const;
  // The task's verdict on an allocation just entered while the task is in s (docs/semantics.md,
  // "Population worlds"): a child's target, s's own, another state's, outside s's corridor.
  ActionOutcome<Probability>::Kind verdict(StateId s, const std::uint32_t* roles, StateId* entered) const;
  // The role an action switches to, or -1.
  RoleId switch_role(ActionId a) const;
  // What a robot of role `own` observes when it reads the robots it sees besides itself as
  // `others_read` (counts by role; view.others of them): an observation, or -1 for nothing.
  ObsId observation_of_reading(RoleId own, const std::vector<std::uint32_t>& others_read) const;

private:
  template <class Number, class Chance>
  void observe_as(const std::uint32_t* roles, RoleId own, std::vector<Chance>& out) const;
  // The double form without misperception from tables built once: what each role observes on each
  // view (the predicates do not change) and the binomials of the hypergeometric weights. The exact
  // form stays the literal sum, which the tests compare it with.
  bool fast_tables() const { return !view_obs_.empty(); }
  void observe_fast(const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const;
  int observation_of(RoleId own, const std::vector<std::uint32_t>& perceived, std::uint32_t seen) const;

  // A predicate's share conditions as integers: count * den OP num * seen, exact and fast.
  struct Condition {
    int role;
    ShareCondition::Op op;
    std::int64_t num, den;
  };
  struct Predicate {
    ObsId obs;
    std::vector<int> self;
    std::vector<Condition> conditions;
  };

  const Model& model_;
  const Population& spec_;
  std::vector<Predicate> predicates_;
  std::size_t roles_;
  std::uint32_t robots_;
  std::vector<std::uint32_t> initial_;
  std::vector<std::vector<std::uint32_t>> lo_, hi_, nominal_;  // by state: the target box and its point
  std::vector<ObsId> observations_;   // every predicate's observation, once, in file order
  std::vector<ActionId> switch_actions_;
  // [own * stride + index(view)]: the observation, or -1; index(view) = sum_{r < R-1} v_r (k+1)^r.
  std::vector<std::int32_t> view_obs_;
  std::size_t view_stride_ = 0;
  std::vector<double> binomial_;                                  // C(n, j) at n * (view.others + 1) + j
  // Scratch for apply(double). The Monte Carlo engine calls it from one thread per TrialRunner, but
  // runners share the world: thread_local keeps them apart.
  static thread_local std::vector<std::uint32_t> next_roles_;
};

}  // namespace mrsc
