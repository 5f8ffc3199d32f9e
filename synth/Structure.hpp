// What the synthesis methods reason with (Sections 4.2.3-4.2.4): where each observation occurs, where
// an Act rule is correct, and the paths of the task DAG from the start to a terminal state.
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstddef>
#include <vector>

namespace mrsc::synth {

// "x occurs in s" for the structural reasoning of the methods: O(s, x) > noise_floor. With the default
// floor 0 this is the dissertation's O(s, x) > 0; a positive floor ignores rare misreadings when deciding
// which aliasing is troublesome and which observations can mark a step (the evaluator always uses the
// full model). docs/synthesis.md, "The noise floor".
class TaskStructure {
public:
  TaskStructure(const Model& model, double noise_floor);

  bool occurs(StateId s, ObsId x) const { return occurs_[idx(s)][idx(x)] != 0; }
  double noise_floor() const { return noise_floor_; }
  // The observations of s that occur there, in the order s lists them.
  const std::vector<ObsId>& observations(StateId s) const { return listed_[idx(s)]; }

private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }
  double noise_floor_;
  std::vector<std::vector<char>> occurs_;  // [s][x]
  std::vector<std::vector<ObsId>> listed_;
};

// The Act rule (x, a) is correct in s (the pair is in X_a(s) of Figs. 4.5 and 4.6): x occurs in s and
// P(s, a, v) > 0 for a child v of s.
bool rule_correct(const Model& model, const TaskStructure& st, ObsId x, ActionId a, StateId s);

// Every path of task edges from the start to a terminal state, depth first with children in edge
// order (so a linear task has one path). Throws LimitError when there are more than max_paths.
std::vector<std::vector<StateId>> task_paths(const Model& model, std::size_t max_paths);

// The model with every O(s, x) <= noise_floor removed (for the set computations of verifier/checks,
// which read O(s, x) > 0). The controller is dropped.
Model structural_model(const Model& model, double noise_floor);

// Task states reachable from the start along task edges, [s].
std::vector<char> task_reachable(const Model& model);

}  // namespace mrsc::synth
