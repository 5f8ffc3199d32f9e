// Eq. 4.1 of Section 4.2.4.3: the interference graph over the observations chosen for messages; two
// observations that interfere must not share a message, so a colouring is a message assignment.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/checks/Coloring.hpp"
#include "mrsc/verifier/checks/CommunicationSets.hpp"

#include <optional>
#include <vector>

namespace mrsc {

// Why I(x_i, x_j) = 1: the first case of Eq. 4.1 that holds, with its witnesses.
//   case 1: both occur in task state s (s_u = s, s_v unused, via unused);
//   case 2: x = via ∈ X_a(s_v) and x_i both occur in s_u, and x_j ∈ X_m(s_v);
//   case 3: the same with x_i and x_j exchanged.
struct Interference {
  int rule = 0;  // 1, 2 or 3
  StateId s_u = -1, s_v = -1;
  ObsId via = -1;
};

// I(x_i, x_j) of Eq. 4.1 read literally, over all task states V_T: X_a(s_v) and X_m(s_v) are the sets of
// `plan` (sets of observations, Fig. 4.6 lines 9 and 15). nullopt when it is 0.
std::optional<Interference> interference(const Model& model, const CommunicationPlan& plan, ObsId xi, ObsId xj);

struct InterferenceEdge {
  int a = -1, b = -1;  // vertex indices, a < b
  Interference why;
};

struct InterferenceGraph {
  std::vector<PickedObservation> vertices;  // vertex k is observation vertices[k].obs, chosen for vertices[k].state
  UndirectedGraph graph;
  std::vector<InterferenceEdge> edges;      // in (a, b) order
};

// The graph of Section 4.2.4.3 over the given observations (each once; a repeated observation is
// dropped). Vertices keep the given order.
InterferenceGraph interference_graph(const Model& model, const CommunicationPlan& plan,
                                     const std::vector<PickedObservation>& observations);

}  // namespace mrsc
