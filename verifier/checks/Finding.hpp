// A design-check finding as a value: severity, a stable code, a sentence for a person, and the
// states, observations, actions and rules it is about (docs/checks.md lists every code).
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mrsc {

// error: the task can never succeed; warning: something can go wrong; note: worth knowing.
enum class Severity { Error, Warning, Note };

std::string_view severity_name(Severity s);  // "error", "warning", "note"

// One round of a witness path: a chain state and the one-round probability of moving into it from
// the previous step (1 for the first step, the initial state).
struct WitnessStep {
  int chain_state = -1;
  std::string state;  // describe_state(): "(S1, m0:2)"
  double probability = 1.0;
};

struct Finding {
  Severity severity = Severity::Note;
  std::string code;     // stable: "unobservable-state", "troublesome-aliasing", ... (docs/checks.md)
  std::string message;  // one or two sentences in the dissertation's vocabulary, names in paper notation
  SourceLoc loc;        // the rule, state or field it is about, when known
  // What it names, ids into the model; the meaning per code is in docs/checks.md. For the aliasing
  // codes, states are where the action is wrong (s_i) and related_states where it is correct (s_j);
  // for unobservable-state, states share one observation set and related_states' sets contain it.
  std::vector<StateId> states;
  std::vector<StateId> related_states;
  std::vector<ObsId> observations;
  std::vector<ActionId> actions;
  std::vector<IStateId> istates;
  std::vector<MessageId> messages;
  std::vector<std::string> rules;    // paper notation (rule_text)
  std::vector<WitnessStep> witness;  // stuck-class only: a shortest path of rounds from the start
};

bool has_error(const std::vector<Finding>& findings);
int count_severity(const std::vector<Finding>& findings, Severity s);

// Stable order for reports: errors first, then warnings, then notes; within a severity the order in
// which the checks produced them (which follows the model file).
void sort_by_severity(std::vector<Finding>& findings);

}  // namespace mrsc
