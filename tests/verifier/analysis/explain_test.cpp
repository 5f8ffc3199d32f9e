// --explain: the split of P(failure) by (task state, rule) and by task state, and P(stuck), checked
// against the brute-force evaluator of docs/semantics.md (tests/support/BruteForce.hpp), which
// shares no code with the chain explain() reads; the failure paths sum back to the total; on the
// aliasing examples the split is what a person finds by hand.
#include "mrsc/parse/ModelReader.hpp"
#include "support/BruteForce.hpp"
#include "support/RandomModel.hpp"
#include "support/TestScale.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"

#include <catch2/catch.hpp>

#include <map>

using namespace mrsc;

namespace {

// P(the trial fails because rule `rule`'s action is applied in task state `at`), by the brute force
// on a transformed model: the rule gets its own copy a' of its action a (the same outcomes in every
// state), and in `at` every outcome of a' that ends the trial in failure (semantics.md step 5:
// `fail`, a task state off E_T, or `at` not listing a under `unlisted: fail`) leads instead to a new
// terminal state T along a new task edge (at, T). Until that moment both models run alike, and
// reaching T ends the trial as the failure did, so P(success in T) is the wanted share.
mpq_class failure_share_by_brute_force(const Model& original, StateId at, int rule) {
  Model m = original;
  World& w = m.world;
  const ActionId a = m.controller->act.at(static_cast<std::size_t>(rule)).action;
  const ActionId copy = w.actions.intern("__explain_test_copy");
  w.action_specs.push_back(w.action_specs.at(static_cast<std::size_t>(a)));
  m.controller->act[static_cast<std::size_t>(rule)].action = copy;
  const StateId t = w.states.intern("__explain_test_T");
  w.state_loc.push_back({});
  w.O.by_state.emplace_back();
  w.P.by_state.emplace_back();
  for (StateId s = 0; s < t; ++s) {
    auto& effects = w.P.by_state[static_cast<std::size_t>(s)];
    const ActionEffect* found = nullptr;
    for (const auto& e : effects)
      if (e.action == a) found = &e;
    if (!found) {
      if (s == at && w.P.unlisted == UnlistedPolicy::Fail) {
        ActionEffect e;
        e.action = copy;
        e.outcomes.push_back({Outcome::Kind::Task, t, Probability::one(), {}});
        effects.push_back(e);
      }
      continue;
    }
    ActionEffect e = *found;
    e.action = copy;
    if (s == at) {
      mpq_class to_t = 0;
      std::vector<Outcome> kept;
      for (const auto& o : e.outcomes) {
        const bool fails = o.kind == Outcome::Kind::Fail ||
                           (o.kind == Outcome::Kind::Task && o.target != s && !m.task.is_edge(s, o.target));
        if (fails) to_t += o.p.exact();
        else kept.push_back(o);
      }
      if (to_t > 0) kept.push_back({Outcome::Kind::Task, t, Probability(to_t), {}});
      e.outcomes = kept;
    }
    effects.push_back(e);
  }
  m.task.terminals.push_back(t);
  m.task.edges.push_back({at, t, {}});
  m.task.finalize(m.state_count());
  const test::BruteForceResult b = test::brute_force(m);
  return b.terminal.at(static_cast<std::size_t>(t));
}

}  // namespace

TEST_CASE("explain's split of P(failure) by task state and rule is the brute force's, on random models", "[explain]") {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(test::random_cases(60)); ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    const test::BruteForceResult whole = test::brute_force(m);
    ExplainOptions o;
    o.paths = 1000000;
    Explanation e = explain(m, o);
    CHECK(e.p_failure == Approx(whole.failure.get_d()).margin(1e-12));
    CHECK(e.p_stuck == Approx(whole.stuck.get_d()).margin(1e-12));
    std::map<std::pair<StateId, int>, double> by_rule;
    for (const auto& x : e.failures) {
      by_rule[{x.at, x.rule}] += x.p;
      CHECK(x.p_shared <= x.p + 1e-15);
      CHECK(x.p_after_move <= x.p + 1e-15);
    }
    std::map<StateId, double> by_state(e.failure_by_state.begin(), e.failure_by_state.end());
    mpq_class sum = 0;
    for (StateId s = 0; s < m.state_count(); ++s) {
      if (m.task.is_terminal(s)) continue;
      mpq_class state_sum = 0;
      for (int r = 0; r < static_cast<int>(m.controller->act.size()); ++r) {
        INFO("state " << m.state_name(s) << ", rule " << r);
        const mpq_class share = failure_share_by_brute_force(m, s, r);
        CHECK(by_rule[{s, r}] == Approx(share.get_d()).margin(1e-12));
        state_sum += share;
        if (share > 0) ++checked;
      }
      INFO("state " << m.state_name(s));
      CHECK(by_state[s] == Approx(state_sum.get_d()).margin(1e-12));
      sum += state_sum;
    }
    // The shares are a partition: they add up to the brute force's own P(failure).
    CHECK(sum == whole.failure);
    double paths = 0;
    for (const auto& p : e.paths) paths += p.p;
    REQUIRE(e.paths_complete);
    CHECK(paths == Approx(whole.failure.get_d()).margin(1e-12));
    for (std::size_t k = 1; k < e.paths.size(); ++k) CHECK(e.paths[k - 1].p >= e.paths[k].p);
  }
  CHECK(checked >= test::scaled_threshold(60, 60));  // the models do fail, in many (state, rule) places
}

TEST_CASE("the stateless aliasing controller fails through <x> in S0, an observation S1 shares", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.robots = 1;
  Explanation e = explain(m, {});
  REQUIRE(e.failures.size() == 1);
  CHECK(m.state_name(e.failures[0].at) == "S0");
  CHECK(e.failures[0].rule == 1);  // Act(<x>, *, {}, <b>)
  CHECK(e.failures[0].p == Approx(0.5));
  REQUIRE(e.failures[0].shared_with.size() == 1);
  CHECK(m.state_name(e.failures[0].shared_with[0]) == "S1");
  REQUIRE(e.paths.size() == 1);
  CHECK(e.paths[0].steps.empty());
  CHECK(e.paths[0].p == Approx(0.5));
}

TEST_CASE("with two robots the failures after a mid-round move are attributed to the state entered", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.robots = 2;
  Explanation e = explain(m, {});
  // Both <a>: the second <a> is applied in S1 (unlisted: fail); that failure happens in S1 after the
  // move S0 -> S1 by rule 1, with probability 1/4.
  bool found = false;
  for (const auto& p : e.paths)
    if (p.steps.size() == 1 && m.state_name(p.steps[0].entered) == "S1" && m.state_name(p.at) == "S1" && p.rule == 0) {
      CHECK(p.p == Approx(0.25));
      found = true;
    }
  CHECK(found);
  // The same failure in the split: all of it after a move, none of it through aliasing (<y> occurs
  // only in S0, where the robot saw it); the S0 failure is all aliasing, none after a move.
  for (const auto& x : e.failures) {
    if (m.state_name(x.at) == "S1" && x.rule == 0) {
      CHECK(x.p == Approx(0.25));
      CHECK(x.p_after_move == Approx(0.25));
      CHECK(x.p_shared == 0.0);
    }
    if (m.state_name(x.at) == "S0" && x.rule == 1) {
      CHECK(x.p_shared == Approx(0.5));
      CHECK(x.p_after_move == 0.0);
    }
  }
}

TEST_CASE("a stuck controller's P(stuck) is attributed to the task state where it is stuck", "[explain]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/communication.yaml").model;
  m.robots = 1;
  Explanation e = explain(m, {});
  REQUIRE(e.stuck.size() == 1);
  CHECK(m.state_name(e.stuck[0].state) == "S1");
  CHECK(e.stuck[0].p == Approx(1.0));
}
