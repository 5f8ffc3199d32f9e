// Fig. 4.6 steps 2-3 on hand-built models (X_c, X_a, X_m, the Fig. 4.4 baseline, the pick) and Eq. 4.1
// against a separate transcription with std::set on random models.
#include "Examples.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/checks/Coloring.hpp"
#include "mrsc/verifier/checks/CommunicationSets.hpp"
#include "mrsc/verifier/checks/InterferenceGraph.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace mrsc;
using test::action;
using test::obs;
using test::state;
using test::with_code;

namespace {

std::vector<ObsId> ids(const Model& m, std::initializer_list<const char*> names) {
  std::vector<ObsId> out;
  for (const char* n : names) out.push_back(obs(m, n));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("the aliasing example needs one message: X_m(S1) = {<z>} guards <x>", "[checks][comm-sets]") {
  Model m = test::example_model("aliasing/stateless.yaml");
  CommunicationPlan plan = communication_sets(m, action_rules_for_coloring(m));
  const StateId s0 = state(m, "S0"), s1 = state(m, "S1");
  CHECK(plan.of(s0).unique == ids(m, {"<y>"}));
  CHECK(plan.of(s0).action == ids(m, {"<y>"}));
  CHECK(plan.of(s0).message.empty());  // X_a ⊆ X_c: no message needed
  CHECK(plan.of(s1).unique == ids(m, {"<z>"}));
  CHECK(plan.of(s1).action == ids(m, {"<x>"}));
  CHECK(plan.of(s1).message == ids(m, {"<z>"}));
  auto picks = pick_message_observations(m, plan);
  REQUIRE(picks.size() == 1);
  CHECK(picks[0].state == s1);
  CHECK(picks[0].obs == obs(m, "<z>"));
}

TEST_CASE("the Fig. 4.4 baseline maps every observation of u to every action leading along (u, v), honouring triggers", "[checks][comm-sets]") {
  Model m = test::example_model("aliasing/stateless.yaml");
  m.controller.reset();
  // Start without triggers (the example file has them): every action then pairs with everything.
  const auto file_specs = m.world.action_specs;
  for (auto& spec : m.world.action_specs) spec.trigger.reset();
  auto text = [&](const std::vector<ActRule>& rules) {
    std::vector<std::string> out;
    for (const auto& r : rules) {
      CHECK(r.in == kAnyIState);
      CHECK(r.needs.empty());
      CHECK(r.p.is_one());
      out.push_back(m.obs_name(r.on) + " " + m.action_name(r.action));
    }
    return out;
  };
  CHECK(text(baseline_act_rules(m)) == std::vector<std::string>{"<y> <a>", "<x> <a>", "<x> <b>", "<z> <b>"});
  bool from_controller = true;
  CHECK(text(action_rules_for_coloring(m, &from_controller)).size() == 4);
  CHECK_FALSE(from_controller);

  m.world.action_specs[static_cast<std::size_t>(action(m, "<b>"))].trigger = obs(m, "<x>");
  CHECK(text(baseline_act_rules(m)) == std::vector<std::string>{"<y> <a>", "<x> <a>", "<x> <b>"});
  // With the baseline, <x> is an action observation of S0 as well (it is paired with <a> there).
  CommunicationPlan plan = communication_sets(m, baseline_act_rules(m));
  CHECK(plan.of(state(m, "S0")).action == ids(m, {"<y>", "<x>"}));
  CHECK(plan.of(state(m, "S0")).message == ids(m, {"<y>"}));

  // With both triggers of the file, each edge's action pairs with its own observation only.
  m.world.action_specs = file_specs;
  CHECK(text(baseline_act_rules(m)) == std::vector<std::string>{"<y> <a>", "<x> <b>"});
}

TEST_CASE("the pick takes the most probable observation of X_m, ties broken by name", "[checks][comm-sets]") {
  Model m = test::example_model("checks/interference.yaml");
  CommunicationPlan plan = communication_sets(m, action_rules_for_coloring(m));
  // Give S0 a second unique observation: first less likely, then equally likely with a smaller name.
  const StateId s0 = state(m, "S0");
  auto& o = m.world.O.by_state[static_cast<std::size_t>(s0)];
  ObsId extra = m.world.observations.intern("<t0>");
  o[0].p = Probability(mpq_class(1, 4));
  o.push_back({extra, Probability(mpq_class(1, 8)), {}});
  plan = communication_sets(m, action_rules_for_coloring(m));
  CHECK(plan.of(s0).message.size() == 2);
  CHECK(pick_message_observations(m, plan).front().obs == obs(m, "<u0>"));
  o.back().p = Probability(mpq_class(1, 4));
  plan = communication_sets(m, action_rules_for_coloring(m));
  CHECK(pick_message_observations(m, plan).front().obs == extra);  // "<t0>" < "<u0>"
  CHECK(all_message_observations(plan).size() == 7);
}

TEST_CASE("the known interference graph is built exactly; greedy uses 4 messages, exact proves 3", "[checks][comm-sets]") {
  Model m = test::example_model("checks/interference.yaml");
  CommunicationPlan plan = communication_sets(m, action_rules_for_coloring(m));
  InterferenceGraph g = interference_graph(m, plan, pick_message_observations(m, plan));
  REQUIRE(g.vertices.size() == 6);
  const std::set<std::pair<int, int>> expected{{0, 2}, {0, 3}, {0, 4}, {1, 3}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {2, 5}, {3, 5}};
  std::set<std::pair<int, int>> got;
  for (int k = 0; k < 6; ++k) CHECK(m.obs_name(g.vertices[static_cast<std::size_t>(k)].obs) == "<u" + std::to_string(k) + ">");
  for (const auto& e : g.edges) {
    got.insert({e.a, e.b});
    CHECK(e.why.rule == 2);  // the <u> never occur together: every edge comes from a guarded <a>
  }
  CHECK(got == expected);
  CHECK(color_greedy(g.graph).colors == 4);
  Coloring e = color_exact(g.graph, 10.0);
  CHECK(e.colors == 3);
  CHECK(e.proved_optimal);
}

TEST_CASE("Eq. 4.1 agrees with a direct set transcription on every pair of observations of 100 random models", "[checks][comm-sets]") {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Model m = test::random_model(seed);
    if (seed % 2) m.controller.reset();  // half with the baseline rules
    INFO("seed " << seed);
    CommunicationPlan plan = communication_sets(m, action_rules_for_coloring(m));
    const int S = m.state_count(), X = m.world.observations.size();
    auto O = [&](StateId s, ObsId x) { return !m.task.is_terminal(s) && m.world.O.probability(s, x) > 0; };
    std::vector<std::set<ObsId>> Xa(static_cast<std::size_t>(S)), Xm(static_cast<std::size_t>(S));
    for (StateId s = 0; s < S; ++s) {
      for (ObsId x : plan.of(s).action) Xa[static_cast<std::size_t>(s)].insert(x);
      for (ObsId x : plan.of(s).message) Xm[static_cast<std::size_t>(s)].insert(x);
      // X_m is X_c or empty, and X_c holds exactly the observations of s seen nowhere else.
      for (ObsId x : plan.of(s).unique)
        for (StateId t = 0; t < S; ++t) CHECK((t == s) == O(t, x));
      CHECK((plan.of(s).message.empty() || plan.of(s).message == plan.of(s).unique));
    }
    for (ObsId xi = 0; xi < X; ++xi)
      for (ObsId xj = 0; xj < X; ++xj) {
        bool i1 = false, i2 = false, i3 = false;
        for (StateId s = 0; s < S; ++s) i1 = i1 || (O(s, xi) && O(s, xj));
        for (StateId su = 0; su < S; ++su)
          for (StateId sv = 0; sv < S; ++sv)
            for (ObsId x : Xa[static_cast<std::size_t>(sv)]) {
              i2 = i2 || (O(su, x) && Xm[static_cast<std::size_t>(sv)].count(xj) && O(su, xi));
              i3 = i3 || (O(su, x) && Xm[static_cast<std::size_t>(sv)].count(xi) && O(su, xj));
            }
        auto got = interference(m, plan, xi, xj);
        CHECK(got.has_value() == (i1 || i2 || i3));
        if (got) CHECK(got->rule == (i1 ? 1 : i2 ? 2 : 3));
      }
  }
}
