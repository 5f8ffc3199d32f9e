// A controller under construction: rules by ids of the world (observations, actions) and by name for
// what the controller itself introduces (internal states m0, m1, ..., messages c0, c1, ...).
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>
#include <vector>

namespace mrsc::synth {

struct DraftIState {
  std::string in;  // "*" for any
  ObsId on = -1;
  std::string to;
  Probability p = Probability::one();
};

struct DraftComm {
  ObsId on = -1;
  std::string send;
  Probability p = Probability::one();
};

struct DraftAct {
  ObsId on = -1;
  std::string in = "*";
  std::vector<std::string> needs;  // in the order given; duplicates removed when built
  ActionId action = -1;
  Probability p = Probability::one();
};

struct ControllerDraft {
  std::string initial = "m0";
  std::vector<std::string> istates;  // declared order after the initial one (others by first use)
  std::vector<std::string> messages;  // declared order (others by first use)
  std::vector<DraftIState> istate;
  std::vector<DraftComm> comm;
  std::vector<DraftAct> act;
};

// The controller of the draft: internal states numbered initial first, then `istates`, then in order of
// use; messages `messages` first, then in order of use; every Act rule's needs sorted by id.
Controller build_controller(const ControllerDraft& draft);

// A copy of the world and task of `model` with this controller (no declared class: the writer derives it).
Model with_controller(const Model& model, const ControllerDraft& draft);

// The Fig. 4.4 rules as a draft (Act rules only, "*" and {}).
ControllerDraft act_only_draft(const std::vector<ActRule>& rules);

// A probability with at most `digits` decimals, nearest to p in [0, 1]; when keep_positive and p > 0,
// never 0 (the smallest step 10^-digits instead), so that rounding does not remove a rule.
// With up, the next multiple of 10^-digits at or above p instead of the nearest.
Probability decimal_probability(double p, int digits, bool keep_positive, bool up = false);

// p exactly as the double it is (for evaluating optimizer iterates without rounding).
Probability exact_probability(double p);

}  // namespace mrsc::synth
