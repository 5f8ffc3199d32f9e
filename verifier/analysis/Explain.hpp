// `mrsc analyze --explain`: where P(failure) and P(stuck) come from, split by task state, action and
// Act rule, and the most probable failure paths, all from the exact chain's expected visits.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/analysis/TaskFlow.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <vector>

namespace mrsc {

struct ExplainOptions {
  solver::SolverOptions solver;  // a double solver (rational is refused: use the default)
  BuildOptions build;            // track_rules is set by explain()
  int paths = 5;                 // --paths k
  int max_prefixes = 20000;      // bound on the path search; what is left is reported as unexplored
};

// Failure caused by one Act rule's action applied in one task state.
struct FailureShare {
  StateId at = -1;   // the task state at the moment the action was applied (s_cur)
  int rule = -1;     // index into controller.act
  double p = 0.0;
  // Of p: the part where the rule's observation, in the task state where the robot made it, also
  // occurs in another task state (perceptual aliasing, Section 4.2.2.3), and those other states.
  double p_shared = 0.0;
  std::vector<StateId> shared_with;
  // Of p: the part where an earlier action of the same round had already moved the task, so the
  // action was applied in another state than the one its robot observed (docs/semantics.md step 5).
  double p_after_move = 0.0;
};

struct StuckShare {
  StateId state = -1;  // the task state of the closed classes where the trial is stuck
  double p = 0.0;
  int chain_states = 0;
};

// One way a trial fails: the moves it made (the rule that fired and the task state entered),
// then the rule whose action failed in task state `at`.
struct FailurePath {
  std::vector<PathStep> steps;  // act = Act rule index
  StateId at = -1;
  int rule = -1;
  double p = 0.0;
};

struct Explanation {
  double p_failure = 0.0, p_stuck = 0.0;
  std::vector<FailureShare> failures;         // sorted by p, largest first; sums to p_failure
  std::vector<std::pair<StateId, double>> failure_by_state;  // sums to p_failure
  std::vector<StuckShare> stuck;              // sums to p_stuck
  std::vector<EdgeFlow> edge_flows;           // P(moving along each task edge), task edge order (TaskFlow.hpp)
  std::vector<FailurePath> paths;             // the k most probable, largest first
  bool paths_complete = true;                 // every path prefix was explored
  double unexplored = 0.0;                    // probability mass of prefixes not explored
  int states = 0;
};

// Throws as analyze() does.
Explanation explain(const Model& model, const ExplainOptions& options);

}  // namespace mrsc
