// The task DAG's edge flows (TaskFlow.hpp): equal to the brute force's P(taking each edge) on random
// models, conserved at every task state against analyze's reach and terminals and explain's failure
// and stuck mass, and what a person finds by hand on the aliasing example.
#include "mrsc/parse/ModelReader.hpp"
#include "support/BruteForce.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"
#include "mrsc/verifier/analysis/TaskFlow.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace mrsc;

namespace {

Explanation explain_without_paths(const Model& m) {
  ExplainOptions o;
  o.paths = 0;
  return explain(m, o);
}

// Per task state: the flow into it, the flow out of it, and the failure and stuck mass ending there.
struct Balance {
  std::vector<double> in, out, failure, stuck;
};

Balance balance(const Model& m, const Explanation& e) {
  const auto n = static_cast<std::size_t>(m.state_count());
  Balance b{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (const EdgeFlow& f : e.edge_flows) {
    b.out[static_cast<std::size_t>(f.from)] += f.p;
    b.in[static_cast<std::size_t>(f.to)] += f.p;
  }
  for (const auto& [s, p] : e.failure_by_state) b.failure[static_cast<std::size_t>(s)] += p;
  for (const auto& s : e.stuck) b.stuck[static_cast<std::size_t>(s.state)] += s.p;
  return b;
}

}  // namespace

TEST_CASE("the edge flows are the brute force's P(taking the edge), on random models", "[taskflow]") {
  int positive = 0, below_reach = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    INFO("seed " << seed);
    const Model m = test::random_model(seed);
    test::BruteForceOptions bo;
    bo.edge_flows = true;
    const test::BruteForceResult b = test::brute_force(m, bo);
    const Explanation e = explain_without_paths(m);
    REQUIRE(e.edge_flows.size() == m.task.edges.size());
    REQUIRE(b.edge_flow.size() == m.task.edges.size());
    for (std::size_t k = 0; k < m.task.edges.size(); ++k) {
      INFO("edge " << m.state_name(m.task.edges[k].from) << " -> " << m.state_name(m.task.edges[k].to));
      CHECK(e.edge_flows[k].from == m.task.edges[k].from);
      CHECK(e.edge_flows[k].to == m.task.edges[k].to);
      CHECK(e.edge_flows[k].p == Approx(b.edge_flow[k].get_d()).margin(1e-12));
      if (b.edge_flow[k] > 0) ++positive;
      // An edge into a state with another way in: its flow is not just the target's reach.
      if (b.edge_flow[k] > 0 && b.edge_flow[k] < b.reach[static_cast<std::size_t>(m.task.edges[k].to)]) ++below_reach;
    }
  }
  CHECK(positive >= 60);
  CHECK(below_reach >= 5);
}

TEST_CASE("flow is conserved at every task state: in = reach, reach - out = failure + stuck there", "[taskflow]") {
  int with_failure = 0, with_stuck = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    INFO("seed " << seed);
    const Model m = test::random_model(seed);
    const AnalysisResult a = analyze(m, AnalysisOptions{});
    const Explanation e = explain_without_paths(m);
    const Balance b = balance(m, e);
    std::vector<double> terminal(static_cast<std::size_t>(m.state_count()), 0.0);
    for (const auto& [t, p] : a.terminal) terminal[static_cast<std::size_t>(t)] = p.value;
    for (StateId s = 0; s < m.state_count(); ++s) {
      INFO("state " << m.state_name(s));
      const auto k = static_cast<std::size_t>(s);
      const double reach = a.reach[k].value;
      if (s == m.task.start) {
        CHECK(reach == 1.0);
        CHECK(b.in[k] == 0.0);  // nothing leads back to the start of a DAG
      } else {
        CHECK(b.in[k] == Approx(reach).margin(1e-12));
      }
      CHECK(b.out[k] <= reach + 1e-12);
      if (m.task.is_terminal(s)) {
        CHECK(b.in[k] == Approx(terminal[k]).margin(1e-12));
        CHECK(b.out[k] == 0.0);  // the trial ends there
      } else {
        CHECK(reach - b.out[k] == Approx(b.failure[k] + b.stuck[k]).margin(1e-12));
      }
      if (b.failure[k] > 0) ++with_failure;
      if (b.stuck[k] > 0) ++with_stuck;
    }
  }
  // Both ways of ending in a non-terminal state occur, so both terms of the balance are tested.
  CHECK(with_failure >= 20);
  CHECK(with_stuck >= 3);
}

TEST_CASE("the stateless aliasing controller's flows, by hand", "[taskflow]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  SECTION("one robot: S0 -> S1 on <y> (1/2); in S1 it waits for <x>, so every trial reaching S1 goes on") {
    m.robots = 1;
    const Explanation e = explain_without_paths(m);
    REQUIRE(e.edge_flows.size() == 2);
    CHECK(e.edge_flows[0].p == Approx(0.5).margin(1e-15));
    CHECK(e.edge_flows[1].p == Approx(0.5).margin(1e-15));
  }
  SECTION("two robots: <y><y> (1/4) moves and then fails in S1; <y><x> (1/2) moves and succeeds when <a> goes first") {
    m.robots = 2;
    const Explanation e = explain_without_paths(m);
    REQUIRE(e.edge_flows.size() == 2);
    CHECK(e.edge_flows[0].p == Approx(0.5).margin(1e-15));   // 1/4 + 1/2 * 1/2, moves made mid-round
    CHECK(e.edge_flows[1].p == Approx(0.25).margin(1e-15));  // the second move of the same round
  }
}

TEST_CASE("edge flows need the chain's moves recorded", "[taskflow]") {
  const Model m = test::random_model(1);
  const AbsorbingChain<double> chain = build_chain<double>(m, BuildOptions{});  // track_rules off
  const ChainSolution<double> sol = solve_chain(chain, solver::SolverOptions{});
  CHECK_THROWS_AS(edge_flows(m, chain, sol), AnalysisError);
}
