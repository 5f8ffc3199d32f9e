// The controller checks of `mrsc check` against the task (issue 4, section 2): troublesome aliasing,
// rules that never fire, dead ends and stuck classes, and the class of the taxonomy (Section 3.5).
#pragma once

#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/verifier/checks/Aliasing.hpp"
#include "mrsc/verifier/checks/Finding.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct ControllerCheckOptions {
  bool use_chain = true;                  // build the exact chain for the chain-based checks
  std::uint64_t max_states = 10'000'000;  // its --max-states guard; beyond it those checks are skipped
  // The chain is built lumped (IStateLumping.hpp); where that lumps internal states it is rebuilt
  // per internal state, so the guards know exactly which internal states robots hold, unless that
  // chain passes these sizes (then the lumped one stays, and can leave a guard undecided).
  std::uint64_t unlumped_max_states = 100'000;
  std::uint64_t unlumped_max_transitions = 2'000'000;
  int max_stuck_classes = 10;             // closed classes reported with a witness (the rest are counted)
  // When the double chain shows a closed class or no success, it is rebuilt in exact rationals to
  // confirm (a tiny probability can underflow to 0 in doubles) if it is at most this big.
  int exact_confirm_max_states = 5000;
  int exact_confirm_max_robots = 64;
  // --time-limit and SIGINT/SIGTERM, polled by the chain builds (StoppedError: never a skipped chain).
  const StopCondition* stop = nullptr;
};

struct ChainSummary {
  bool built = false;
  std::string skipped;  // why it was not built ("" when built)
  int states = 0;
  std::int64_t transitions = 0;
  int closed_classes = 0;
  bool success_reachable = false;
  bool exact = false;  // closed classes and success were decided on the chain in exact rationals
  bool lumped = false; // built with internal states that act alike counted together
};

// Why a class axis is what it is: the first rule that makes it so, or "" for the default (DAct, NoIS,
// NoComm).
struct ClassReasons {
  std::string probabilistic, internal_state, communication;
};

struct ControllerReport {
  ControllerClass derived;
  std::optional<ControllerClass> declared;
  ClassReasons reasons;
  AliasingReport aliasing;
  ChainSummary chain;
  std::vector<Finding> findings;  // in the order the checks ran; see sort_by_severity()
};

// Requires model.controller (InputError otherwise). Never throws LimitError: a chain past
// options.max_states becomes a "chain-skipped" note.
ControllerReport check_controller(const Model& model, const ControllerCheckOptions& options = {});

ClassReasons class_reasons(const Model& model);

}  // namespace mrsc
