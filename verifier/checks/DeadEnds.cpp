// Static dead ends over the task DAG and the chain's closed classes with BFS witnesses.
// (verifier/checks/DeadEnds.hpp; transient_system() finds the classes.)
#include "mrsc/verifier/checks/DeadEnds.hpp"

#include "mrsc/verifier/analysis/TransientSystem.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"

#include <algorithm>
#include <deque>

namespace mrsc {

namespace {
std::size_t z(int i) { return static_cast<std::size_t>(i); }

bool reaches(const Model& model, StateId u, ActionId a, StateId v) {
  const ActionEffect* e = model.world.P.find(u, a);
  if (!e) return false;
  for (const auto& o : e->outcomes)
    if (o.kind == Outcome::Kind::Task && o.target == v && !o.p.is_zero()) return true;
  return false;
}
}  // namespace

TaskProgress task_progress(const Model& model, const ControllerReach& reach) {
  const auto& edges = model.task.edges;
  const int A = model.world.actions.size();
  TaskProgress p;
  p.edge_at_start.assign(edges.size(), 0);
  p.edge_mid_round.assign(edges.size(), 0);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    StateId u = edges[k].from, v = edges[k].to;
    if (!reach.task_reachable[z(u)]) continue;
    for (ActionId a = 0; a < A; ++a) {
      if (!reaches(model, u, a, v)) continue;
      if (reach.choosable[z(u)][z(a)]) p.edge_at_start[k] = 1;
      if (model.robots >= 2 && reach.ancestor_choosable[z(u)][z(a)]) p.edge_mid_round[k] = 1;
    }
  }
  std::vector<char> forward(z(model.state_count()), 0);
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (p.edge_at_start[k]) forward[z(edges[k].from)] = 1;
  for (StateId s = 0; s < model.state_count(); ++s)
    if (reach.task_reachable[z(s)] && !model.task.is_terminal(s) && !forward[z(s)]) p.dead_ends.push_back(s);

  std::vector<std::vector<std::size_t>> out_edges(z(model.state_count()));
  for (std::size_t k = 0; k < edges.size(); ++k) out_edges[z(edges[k].from)].push_back(k);
  std::vector<char> seen(z(model.state_count()), 0);
  std::deque<StateId> queue{model.task.start};
  seen[z(model.task.start)] = 1;
  while (!queue.empty()) {
    StateId u = queue.front();
    queue.pop_front();
    if (model.task.is_terminal(u)) p.success_possible = true;
    for (std::size_t k : out_edges[z(u)])
      if ((p.edge_at_start[k] || p.edge_mid_round[k]) && !seen[z(edges[k].to)]) {
        seen[z(edges[k].to)] = 1;
        queue.push_back(edges[k].to);
      }
  }
  return p;
}

template <class Scalar>
StuckReport stuck_classes(const Model& model, const AbsorbingChain<Scalar>& chain, int max_classes) {
  StuckReport out;
  const int n = chain.size();
  for (int i = 0; i < n && !out.success_reachable; ++i) out.success_reachable = is_positive(chain.to_success[z(i)]);
  TransientSystem<Scalar> sys = transient_system(chain);
  out.total_classes = static_cast<int>(sys.closed_classes.size());
  if (sys.closed_classes.empty()) return out;

  // One BFS from the initial state over positive transitions gives every shortest witness.
  const auto& T = chain.transitions;
  std::vector<int> parent(z(n), -1), dist(z(n), -1);
  std::vector<double> step_p(z(n), 1.0);
  std::deque<int> queue{chain.initial};
  dist[z(chain.initial)] = 0;
  while (!queue.empty()) {
    int i = queue.front();
    queue.pop_front();
    for (std::int64_t k = T.begin[z(i)]; k < T.begin[z(i) + 1]; ++k) {
      int j = T.index[static_cast<std::size_t>(k)];
      if (!is_positive(T.value[static_cast<std::size_t>(k)]) || dist[z(j)] >= 0) continue;
      dist[z(j)] = dist[z(i)] + 1;
      parent[z(j)] = i;
      step_p[z(j)] = to_double(T.value[static_cast<std::size_t>(k)]);
      queue.push_back(j);
    }
  }

  struct Entry {
    int cls, target, length;
  };
  std::vector<Entry> entries;
  for (std::size_t c = 0; c < sys.closed_classes.size(); ++c) {
    int best = -1;
    for (int i : sys.closed_classes[c])
      if (dist[z(i)] >= 0 && (best < 0 || dist[z(i)] < dist[z(best)])) best = i;
    if (best >= 0) entries.push_back({static_cast<int>(c), best, dist[z(best)]});
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.length < b.length; });
  for (const Entry& e : entries) {
    if (static_cast<int>(out.classes.size()) >= max_classes) break;
    StuckClass sc;
    sc.members = sys.closed_classes[z(e.cls)];
    for (int i : sc.members) sc.task_states.push_back(chain.task_state[z(i)]);
    std::sort(sc.task_states.begin(), sc.task_states.end());
    sc.task_states.erase(std::unique(sc.task_states.begin(), sc.task_states.end()), sc.task_states.end());
    for (int i = e.target; i >= 0; i = parent[z(i)])
      sc.witness.push_back(WitnessStep{i, describe_state(model, chain, i), i == chain.initial ? 1.0 : step_p[z(i)]});
    std::reverse(sc.witness.begin(), sc.witness.end());
    out.classes.push_back(std::move(sc));
  }
  return out;
}

template StuckReport stuck_classes<double>(const Model&, const AbsorbingChain<double>&, int);
template StuckReport stuck_classes<mpq_class>(const Model&, const AbsorbingChain<mpq_class>&, int);

}  // namespace mrsc
