// The static analysis is a sound over-approximation, checked against the exact chain and the exact
// analysis on random models: what it rules out never happens.
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/checks/Aliasing.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"
#include "mrsc/verifier/checks/DeadEnds.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {

constexpr int kSeeds = 80;

AnalysisResult exact(const Model& m) {
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  return analyze(m, o);
}

void same_result(const AnalysisResult& a, const AnalysisResult& b) {
  CHECK(*a.p_success.exact == *b.p_success.exact);
  CHECK(*a.p_failure.exact == *b.p_failure.exact);
  CHECK(*a.p_stuck.exact == *b.p_stuck.exact);
  REQUIRE(a.reach.size() == b.reach.size());
  for (std::size_t s = 0; s < a.reach.size(); ++s) CHECK(*a.reach[s].exact == *b.reach[s].exact);
}

}  // namespace

TEST_CASE("removing a rule the static analysis says never fires leaves the exact analysis unchanged", "[checks][soundness]") {
  int removed = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed << ", " << m.robots << " robots");
    ControllerReach reach = controller_reach(m);
    const AnalysisResult base = exact(m);
    auto drop = [&](auto member, const RuleReach& rr, const char* list_name) {
      for (std::size_t k = 0; k < rr.never.size(); ++k) {
        if (rr.never[k] == NeverFires::No) continue;
        INFO(list_name << " rule " << k);
        Model without = m;
        auto& list = (*without.controller).*member;
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(k));
        same_result(exact(without), base);
        ++removed;
      }
    };
    drop(&Controller::istate, reach.istate, "IState");
    drop(&Controller::comm, reach.comm, "Comm");
    drop(&Controller::act, reach.act, "Act");
  }
  CHECK(removed >= 10);  // the random models do contain such rules
}

TEST_CASE("internal states held on the exact chain are among those the static analysis allows", "[checks][soundness]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    ControllerReach reach = controller_reach(m);
    BuildOptions every_istate;
    every_istate.lump = false;  // the internal states really held (lumped: the next test case)
    AbsorbingChain<double> chain = build_chain<double>(m, every_istate);
    auto start = chain_round_start_istates(m, chain);
    const Controller& c = *m.controller;
    for (StateId s = 0; s < m.state_count(); ++s) {
      if (m.task.is_terminal(s)) continue;
      for (int k = 0; k < c.istates.size(); ++k)
        if (start[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)]) CHECK(reach.held[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)]);
      for (const auto& w : m.world.O.of(s)) {
        if (w.p.is_zero()) continue;
        auto after = istates_after_update(c, start[static_cast<std::size_t>(s)], w.obs);
        for (int k = 0; k < c.istates.size(); ++k)
          if (after[static_cast<std::size_t>(k)]) CHECK(reach.held[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)]);
      }
    }
  }
}

TEST_CASE("on a lumped chain, 'held' is held and every internal state held is 'held' or 'maybe'", "[checks][soundness]") {
  int maybes = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    BuildOptions every_istate;
    every_istate.lump = false;
    auto exact = chain_round_start_istates(m, build_chain<double>(m, every_istate));
    auto lumped = chain_round_start_istates(m, build_chain<double>(m, BuildOptions{}));
    for (StateId s = 0; s < m.state_count(); ++s)
      for (int k = 0; k < m.controller->istates.size(); ++k) {
        const char e = exact[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)];
        const char l = lumped[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)];
        if (l == 1) CHECK(e == 1);
        if (e == 1) CHECK(l != 0);
        maybes += l == 2;
      }
  }
  CHECK(maybes > 0);  // the random models do lump
}

TEST_CASE("a static 'never succeeds' agrees with the exact analysis, and every witness is a path of the chain", "[checks][soundness]") {
  int never = 0, stuck = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    ControllerReach reach = controller_reach(m);
    TaskProgress p = task_progress(m, reach);
    AnalysisResult r = exact(m);
    if (!p.success_possible) {
      ++never;
      CHECK(*r.p_success.exact == 0);
    }
    AbsorbingChain<double> chain = build_chain<double>(m, BuildOptions{});
    StuckReport sr = stuck_classes(m, chain, 100);
    CHECK(sr.success_reachable == (*r.p_success.exact > 0));
    CHECK((sr.total_classes > 0) == (*r.p_stuck.exact > 0));
    for (const StuckClass& sc : sr.classes) {
      ++stuck;
      REQUIRE_FALSE(sc.witness.empty());
      CHECK(sc.witness.front().chain_state == chain.initial);
      CHECK(std::find(sc.members.begin(), sc.members.end(), sc.witness.back().chain_state) != sc.members.end());
      for (std::size_t i = 1; i < sc.witness.size(); ++i) {
        int from = sc.witness[i - 1].chain_state, to = sc.witness[i].chain_state;
        double p_step = 0;
        for (auto k = chain.transitions.begin[static_cast<std::size_t>(from)]; k < chain.transitions.begin[static_cast<std::size_t>(from) + 1]; ++k)
          if (chain.transitions.index[static_cast<std::size_t>(k)] == to) p_step += chain.transitions.value[static_cast<std::size_t>(k)];
        CHECK(p_step > 0);
        CHECK(sc.witness[i].probability == Approx(p_step));
      }
    }
  }
  CHECK(stuck > 0);  // the random models exercise both
  INFO("static never-succeeds: " << never);
}

TEST_CASE("check_controller runs on every random model without throwing", "[checks][soundness]") {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    ControllerReport r;
    REQUIRE_NOTHROW(r = check_controller(m));
    for (const Finding& f : r.findings) {
      CHECK_FALSE(f.code.empty());
      CHECK_FALSE(f.message.empty());
    }
  }
}
