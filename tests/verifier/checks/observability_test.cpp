// The observability checks (issue 4, section 1; Section 4.2.4.2) on hand-built models with known
// answers, and their set and distance computations against direct recomputation on random models.
#include "Examples.hpp"
#include "support/LargeModels.hpp"
#include "support/ModelBuilder.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/checks/Observability.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

using namespace mrsc;
using test::action;
using test::obs;
using test::state;
using test::with_code;
using test::q;

TEST_CASE("a state whose observations are a subset of another's is named fundamentally unobservable", "[checks][observability]") {
  Model m = test::example_model("checks/unobservable.yaml");
  ObservabilityReport r = observability(m);
  REQUIRE(r.unobservable.size() == 1);
  CHECK(r.unobservable[0].states == std::vector<StateId>{state(m, "S0")});
  CHECK(r.unobservable[0].supersets == std::vector<StateId>{state(m, "S1")});
  CHECK(r.unique[static_cast<std::size_t>(state(m, "S0"))].empty());
  CHECK(r.unique[static_cast<std::size_t>(state(m, "S1"))] == std::vector<ObsId>{obs(m, "<r>")});
  REQUIRE(r.closest.has_value());
  CHECK(r.closest->exact == mpq_class(1, 2));

  auto fs = check_observability(m, r);
  auto un = with_code(fs, "unobservable-state");
  REQUIRE(un.size() == 1);
  CHECK(un[0]->severity == Severity::Warning);
  CHECK(un[0]->states == std::vector<StateId>{state(m, "S0")});
  CHECK(un[0]->related_states == std::vector<StateId>{state(m, "S1")});
  CHECK(un[0]->message.find("DAct-NoIS-Comm") != std::string::npos);
  CHECK(with_code(fs, "identical-observations").empty());
  CHECK(with_code(fs, "observation-distance").size() == 1);
}

TEST_CASE("states with identical observation distributions are grouped and at distance 0", "[checks][observability]") {
  Model m = test::ModelBuilder()
                .state("A").state("B").state("C").terminal("T")
                .edge("A", "B").edge("B", "C").edge("C", "T")
                .observe("A", "<p>", q("1/3")).observe("A", "<q>", q("1/3"))
                .observe("B", "<q>", q("1/3")).observe("B", "<p>", q("1/3"))  // same distribution, other order
                .observe("C", "<p>", q("1/3")).observe("C", "<q>", q("2/3"))  // same set, other distribution
                .build();
  ObservabilityReport r = observability(m);
  REQUIRE(r.identical.size() == 1);
  CHECK(r.identical[0] == std::vector<StateId>{0, 1});
  REQUIRE(r.closest.has_value());
  CHECK(r.closest->exact == 0);
  CHECK(r.closest->a == 0);
  CHECK(r.closest->b == 1);
  // Equal sets are one group, not one entry per pair.
  REQUIRE(r.unobservable.size() == 1);
  CHECK(r.unobservable[0].states == std::vector<StateId>{0, 1, 2});
  CHECK(r.unobservable[0].supersets.empty());
  // Nothing is unique, and the distance from C counts "nothing observed" (1/3 in A, 0 in C).
  for (StateId s = 0; s < 3; ++s) CHECK(r.unique[static_cast<std::size_t>(s)].empty());
  CHECK(observation_distance(m, 0, 2).exact == mpq_class(1, 3));
}

TEST_CASE("a state that gives no observation is reported once as blind", "[checks][observability]") {
  Model m = test::ModelBuilder()
                .state("A").state("B").terminal("T").edge("A", "B").edge("B", "T")
                .observe("A", "<p>", q("1"))
                .build();
  ObservabilityReport r = observability(m);
  CHECK(r.blind == std::vector<StateId>{1});
  CHECK(r.unobservable.empty());
  auto fs = check_observability(m, r);
  REQUIRE(with_code(fs, "blind-state").size() == 1);
  CHECK(observation_distance(m, 0, 1).exact == 1);
}

TEST_CASE("observation sets, X_c, subsets and distances agree with a direct recomputation on 100 random models", "[checks][observability]") {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Model m = test::random_model(seed);
    INFO("seed " << seed);
    ObservabilityReport r = observability(m);
    const int S = m.state_count(), X = m.world.observations.size();
    std::vector<std::set<ObsId>> sets(static_cast<std::size_t>(S));
    for (StateId s = 0; s < S; ++s)
      for (ObsId x = 0; x < X; ++x)
        if (!m.task.is_terminal(s) && m.world.O.probability(s, x) > 0) sets[static_cast<std::size_t>(s)].insert(x);
    for (StateId s = 0; s < S; ++s) {
      const auto& got = r.observation_set[static_cast<std::size_t>(s)];
      CHECK(std::set<ObsId>(got.begin(), got.end()) == sets[static_cast<std::size_t>(s)]);
      std::set<ObsId> unique;
      for (ObsId x : sets[static_cast<std::size_t>(s)]) {
        int n = 0;
        for (StateId t = 0; t < S; ++t) n += sets[static_cast<std::size_t>(t)].count(x) ? 1 : 0;
        if (n == 1) unique.insert(x);
      }
      const auto& u = r.unique[static_cast<std::size_t>(s)];
      CHECK(std::set<ObsId>(u.begin(), u.end()) == unique);
    }
    // Every ordered pair with a non-empty subset is reported exactly when set inclusion holds: in one
    // group when the sets are equal, j among the supersets of i's group when the inclusion is strict.
    auto group_of = [&](StateId s) -> const UnobservableGroup* {
      for (const auto& g : r.unobservable)
        if (std::find(g.states.begin(), g.states.end(), s) != g.states.end()) return &g;
      return nullptr;
    };
    for (StateId i : r.states)
      for (StateId j : r.states) {
        if (i == j || sets[static_cast<std::size_t>(i)].empty()) continue;
        const auto& a = sets[static_cast<std::size_t>(i)];
        const auto& b = sets[static_cast<std::size_t>(j)];
        bool sub = std::includes(b.begin(), b.end(), a.begin(), a.end());
        const UnobservableGroup* g = group_of(i);
        bool listed = g && (std::count(g->states.begin(), g->states.end(), j) > 0 ||
                            std::count(g->supersets.begin(), g->supersets.end(), j) > 0);
        CHECK(listed == sub);
      }
    // Distances in doubles, symmetric, within [0, 1], and the closest pair is the minimum.
    double best = 2;
    for (StateId i : r.states)
      for (StateId j : r.states) {
        if (i >= j) continue;
        double d = 0, ni = 1, nj = 1;
        for (ObsId x = 0; x < X; ++x) {
          d += std::fabs(m.world.O.probability(i, x) - m.world.O.probability(j, x));
          ni -= m.world.O.probability(i, x);
          nj -= m.world.O.probability(j, x);
        }
        d = (d + std::fabs(std::max(0.0, ni) - std::max(0.0, nj))) / 2;
        ObservationDistance e = observation_distance(m, i, j);
        CHECK(e.value == Approx(d).margin(1e-12));
        CHECK(observation_distance(m, j, i).exact == e.exact);
        CHECK(e.exact >= 0);
        CHECK(e.exact <= 1);
        best = std::min(best, d);
      }
    if (r.states.size() >= 2) CHECK(r.closest->value == Approx(best).margin(1e-12));
  }
}

TEST_CASE("1000 and 4000 alike states give one grouped finding each, not one per pair (issue 12, defect 5)", "[checks][observability][scale]") {
  for (int n : {1000, 4000}) {
    INFO(n << " states");
    const Model m = test::linear_task(n);
    const auto t0 = std::chrono::steady_clock::now();
    const ObservabilityReport r = observability(m);
    const auto fs = check_observability(m, r);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5.0);
    REQUIRE(r.unobservable.size() == 1);
    CHECK(r.unobservable[0].states.size() == static_cast<std::size_t>(n));
    auto un = with_code(fs, "unobservable-state");
    REQUIRE(un.size() == 1);
    CHECK(un[0]->states.size() == static_cast<std::size_t>(n));
    CHECK_THAT(un[0]->message, Catch::StartsWith("S0, S1, S2, S3, S4, S5, S6, S7, S8, S9 and " + std::to_string(n - 10) +
                                                 " more states give the same observation set {<x>}"));
    CHECK(un[0]->message.size() < 400);
    auto same = with_code(fs, "identical-observations");
    REQUIRE(same.size() == 1);
    CHECK(same[0]->message.size() < 400);
    CHECK(fs.size() == 3);  // those two and the distance note
    REQUIRE(r.closest.has_value());
    CHECK(r.closest->exact == 0);
  }
}

TEST_CASE("a state whose set is contained in many others lists them capped, with the count of the rest", "[checks][observability]") {
  // S0 observes {<x>}; S1 .. S1200 observe {<x>, <y_i>}: 1200 supersets, no two alike.
  Model m = test::linear_task(1201);
  for (int i = 1; i <= 1200; ++i) {
    const ObsId y = m.world.observations.intern("<y" + std::to_string(i) + ">");
    m.world.O.by_state[static_cast<std::size_t>(i)][0].p = q("1/2");
    m.world.O.by_state[static_cast<std::size_t>(i)].push_back({y, q("1/2"), {}});
  }
  const ObservabilityReport r = observability(m);
  REQUIRE(r.unobservable.size() == 1);
  CHECK(r.unobservable[0].states == std::vector<StateId>{0});
  CHECK(r.unobservable[0].supersets.size() == UnobservableGroup::kMaxSupersets);
  CHECK(r.unobservable[0].more_supersets == 1200 - UnobservableGroup::kMaxSupersets);
  auto fs = check_observability(m, r);
  auto un = with_code(fs, "unobservable-state");
  REQUIRE(un.size() == 1);
  CHECK_THAT(un[0]->message, Catch::Contains("can also be made in S1, S2, S3, S4, S5, S6, S7, S8, S9, S10 and 1190 more states"));
}
