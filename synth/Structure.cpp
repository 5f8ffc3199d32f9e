// The structural facts the synthesis methods share: occurrence above the noise floor, correctness of
// an (x, a) pair in a task state, and the start-to-terminal paths of the task DAG (Fig. 4.5, line 4).
#include "mrsc/synth/Structure.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"


namespace mrsc::synth {
namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }
}  // namespace

TaskStructure::TaskStructure(const Model& model, double noise_floor) : noise_floor_(noise_floor) {
  const int S = model.state_count(), X = model.world.observations.size();
  occurs_.assign(z(S), std::vector<char>(z(X), 0));
  listed_.resize(z(S));
  for (StateId s = 0; s < S; ++s) {
    if (model.task.is_terminal(s)) continue;
    for (const auto& w : model.world.O.of(s))
      if (!w.p.is_zero() && w.p.value() > noise_floor && !occurs_[z(s)][z(w.obs)]) {
        occurs_[z(s)][z(w.obs)] = 1;
        listed_[z(s)].push_back(w.obs);
      }
  }
}

bool rule_correct(const Model& model, const TaskStructure& st, ObsId x, ActionId a, StateId s) {
  return !model.task.is_terminal(s) && st.occurs(s, x) && action_correct(model, s, a);
}

std::vector<std::vector<StateId>> task_paths(const Model& model, std::size_t max_paths) {
  std::vector<std::vector<StateId>> paths;
  // Depth first with an explicit stack of (state, next child): a task of many thousand states in a
  // line must not exhaust the call stack. `current` is the path of the states on the stack.
  std::vector<StateId> current;
  std::vector<std::size_t> next_child;
  auto enter = [&](StateId s) {
    current.push_back(s);
    next_child.push_back(0);
    if (model.task.is_terminal(s)) {
      if (paths.size() >= max_paths)
        throw LimitError("the task has more than " + std::to_string(max_paths) +
                         " paths from the start to a terminal state (--max-paths)");
      paths.push_back(current);
    }
  };
  enter(model.task.start);
  while (!current.empty()) {
    const StateId s = current.back();
    const auto& children = model.task.children[z(s)];
    if (model.task.is_terminal(s) || next_child.back() == children.size()) {
      current.pop_back();
      next_child.pop_back();
      continue;
    }
    enter(children[next_child.back()++]);
  }
  return paths;
}

Model structural_model(const Model& model, double noise_floor) {
  Model m = model;
  m.controller.reset();
  for (auto& obs : m.world.O.by_state) {
    std::vector<ObservationWeight> kept;
    for (const auto& w : obs)
      if (!w.p.is_zero() && w.p.value() > noise_floor) kept.push_back(w);
    obs = std::move(kept);
  }
  return m;
}

std::vector<char> task_reachable(const Model& model) {
  std::vector<char> seen(z(model.state_count()), 0);
  std::vector<StateId> stack{model.task.start};
  seen[z(model.task.start)] = 1;
  while (!stack.empty()) {
    StateId s = stack.back();
    stack.pop_back();
    for (StateId v : model.task.children[z(s)])
      if (!seen[z(v)]) {
        seen[z(v)] = 1;
        stack.push_back(v);
      }
  }
  return seen;
}

}  // namespace mrsc::synth
