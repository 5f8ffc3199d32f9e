// Edge flows of the task DAG: each round's recorded moves (segments) weighted by the expected visits
// of the round's chain state. Moves that go on, succeed or fail afterwards all count: the edge was taken.
#include "mrsc/verifier/analysis/TaskFlow.hpp"

#include "mrsc/model/Errors.hpp"

#include <map>
#include <utility>

namespace mrsc {

std::vector<EdgeFlow> edge_flows(const Model& model, const AbsorbingChain<double>& chain, const ChainSolution<double>& solution) {
  if (chain.segments.empty()) throw AnalysisError("edge flows need a chain built with its moves recorded (track_rules)");
  std::vector<EdgeFlow> out;
  std::map<std::pair<StateId, StateId>, std::size_t> edge_index;
  for (const TaskEdge& e : model.task.edges) {
    edge_index.emplace(std::pair{e.from, e.to}, out.size());
    out.push_back(EdgeFlow{e.from, e.to, 0.0});
  }
  // Adds mass to every edge of segment `seg`, which starts in task state `from`.
  auto add_segment = [&](StateId from, int seg, double mass) {
    for (const PathStep& step : chain.segments.at(static_cast<std::size_t>(seg))) {
      auto it = edge_index.find({from, step.entered});
      if (it == edge_index.end())
        throw AnalysisError("a round moved the task from " + model.state_name(from) + " to " + model.state_name(step.entered) +
                            ", which is not a task edge (internal inconsistency)");
      out[it->second].p += mass;
      from = step.entered;
    }
  };
  const TransientSystem<double>& sys = solution.sys;
  // Rounds are only counted from the solvable block: inside a closed class the task never moves
  // (a move would leave the class, the DAG never comes back), so those rounds carry no flow.
  for (int b = 0; b < sys.size(); ++b) {
    const int i = sys.chain_of[static_cast<std::size_t>(b)];
    const auto row = static_cast<std::size_t>(i);
    const double v = solution.visits[static_cast<std::size_t>(b)];
    if (v == 0.0) continue;
    const StateId s = chain.task_state[row];
    for (auto k = chain.move_begin[row]; k < chain.move_begin[row + 1]; ++k) {
      const auto& mv = chain.moves[static_cast<std::size_t>(k)];
      add_segment(s, mv.segment, v * mv.p);
    }
    for (auto k = chain.success_begin[row]; k < chain.success_begin[row + 1]; ++k) {
      const auto& e = chain.successes[static_cast<std::size_t>(k)];
      add_segment(s, e.segment, v * e.p);
    }
    for (auto k = chain.failure_begin[row]; k < chain.failure_begin[row + 1]; ++k) {
      const auto& f = chain.failure_sources[static_cast<std::size_t>(k)];
      add_segment(s, f.segment, v * f.p);
    }
  }
  return out;
}

}  // namespace mrsc
