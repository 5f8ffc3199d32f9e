// Eq. 4.1 (interference of two observations) and the graph of Section 4.2.4.3 built from it.
// A direct transcription: every case quantifies over all task states, as the equation does.
#include "mrsc/verifier/checks/InterferenceGraph.hpp"

#include <algorithm>

namespace mrsc {

namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }

bool observes(const Model& m, StateId s, ObsId x) { return !m.task.is_terminal(s) && m.world.O.probability_exact(s, x).exact() > 0; }

bool contains(const std::vector<ObsId>& set, ObsId x) { return std::binary_search(set.begin(), set.end(), x); }

// Case 2 of Eq. 4.1 for (xi, xj): ∃ s_u, s_v ∃ x ∈ X_a(s_v) (O(s_u, x) > 0 ∧ x_j ∈ X_m(s_v) ∧ O(s_u, x_i) > 0).
std::optional<Interference> guarded_by(const Model& m, const CommunicationPlan& plan, ObsId xi, ObsId xj, int rule) {
  for (StateId sv = 0; sv < m.state_count(); ++sv) {
    const StateCommSets& sets = plan.of(sv);
    if (!contains(sets.message, xj)) continue;
    for (StateId su = 0; su < m.state_count(); ++su) {
      if (!observes(m, su, xi)) continue;
      for (ObsId x : sets.action)
        if (observes(m, su, x)) return Interference{rule, su, sv, x};
    }
  }
  return std::nullopt;
}
}  // namespace

std::optional<Interference> interference(const Model& model, const CommunicationPlan& plan, ObsId xi, ObsId xj) {
  for (StateId s = 0; s < model.state_count(); ++s)
    if (observes(model, s, xi) && observes(model, s, xj)) return Interference{1, s, -1, -1};
  if (auto w = guarded_by(model, plan, xi, xj, 2)) return w;
  if (auto w = guarded_by(model, plan, xj, xi, 3)) return w;
  return std::nullopt;
}

InterferenceGraph interference_graph(const Model& model, const CommunicationPlan& plan,
                                     const std::vector<PickedObservation>& observations) {
  InterferenceGraph g;
  for (const PickedObservation& p : observations) {
    bool seen = std::any_of(g.vertices.begin(), g.vertices.end(), [&](const PickedObservation& q) { return q.obs == p.obs; });
    if (!seen) g.vertices.push_back(p);
  }
  const int n = static_cast<int>(g.vertices.size());
  g.graph = UndirectedGraph(n);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (auto why = interference(model, plan, g.vertices[z(a)].obs, g.vertices[z(b)].obs)) {
        g.graph.add_edge(a, b);
        g.edges.push_back({a, b, *why});
      }
  return g;
}

}  // namespace mrsc
