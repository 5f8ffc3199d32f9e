// The population world of the multi-foraging domain (dissertation Section 5.2) as plain data: roles,
// the view model, observation predicates over the shares seen, switching actions, target allocations.
#pragma once

#include "mrsc/model/Probability.hpp"
#include "mrsc/model/SourceLoc.hpp"
#include "mrsc/model/SymbolTable.hpp"

#include <gmpxx.h>

#include <optional>
#include <vector>

namespace mrsc {

// One comparison of a share with a constant: `Yellow: "< 30%"` (Section 5.2.2.3: observations are
// the shares of each type among the robots seen). Shares and constants are exact rationals.
struct ShareCondition {
  enum class Op { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };
  int role = -1;
  Op op = Op::Equal;
  mpq_class value;  // in [0, 1]
  SourceLoc loc;

  bool holds(const mpq_class& share) const;
};

// An observation symbol and the predicate that makes a robot observe it: every condition holds on
// the shares it sees and, when `self` is given, its own role is one of them. Tried in file order.
struct ObservationPredicate {
  int obs = -1;                         // ObsId
  std::vector<int> self;                // roles; empty: any
  std::vector<ShareCondition> conditions;
  SourceLoc loc;
};

// An allocation as the file states it: a share per role (`Red: 70%`), or a count per role (`Red: 7`)
// for exactly `counts_for` robots.
struct Allocation {
  std::vector<mpq_class> share;  // by role, summing to 1
  std::optional<int> counts_for;  // the N the file's counts were written for
  SourceLoc loc;
};

// "Switch to foraging role r" (Eq. 5.3), taking effect with probability p when applied.
struct RoleSwitch {
  int role = -1;
  Probability p = Probability::one();
  SourceLoc loc;
};

struct Population {
  SymbolTable roles;                 // the puck types, in file order
  SourceLoc roles_loc;
  std::optional<Allocation> initial;  // absent: the start state's target
  int view_others = 0;               // robots seen besides oneself, drawn without replacement
  bool view_self = false;            // whether a robot counts itself among those it sees
  SourceLoc view_loc;
  // misperceive[r][r']: a seen robot of role r is read as r' (r' != r); empty when there is none.
  std::vector<std::vector<Probability>> misperceive;
  SourceLoc misperceive_loc;
  std::vector<ObservationPredicate> observations;  // in file order
  std::vector<std::optional<RoleSwitch>> switches;  // by ActionId
  std::vector<Allocation> targets;                  // by StateId: the allocation that is the task state
  mpq_class tolerance = 0;                          // a target holds within ± tolerance of each share
  SourceLoc tolerance_loc;
  std::vector<std::vector<ShareCondition>> corridor;  // by StateId; empty: no corridor
};

}  // namespace mrsc
