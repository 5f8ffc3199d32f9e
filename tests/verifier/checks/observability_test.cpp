// The observability checks (issue 4, section 1; Section 4.2.4.2) on hand-built models with known
// answers, and their set and distance computations against direct recomputation on random models.
#include "Examples.hpp"
#include "support/ModelBuilder.hpp"
#include "support/RandomModel.hpp"
#include "verifier/checks/Observability.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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
  CHECK(r.unobservable[0].subset == state(m, "S0"));
  CHECK(r.unobservable[0].superset == state(m, "S1"));
  CHECK_FALSE(r.unobservable[0].equal);
  CHECK(r.unique[static_cast<std::size_t>(state(m, "S0"))].empty());
  CHECK(r.unique[static_cast<std::size_t>(state(m, "S1"))] == std::vector<ObsId>{obs(m, "<r>")});
  REQUIRE(r.closest.has_value());
  CHECK(r.closest->exact == mpq_class(1, 2));

  auto fs = check_observability(m, r);
  auto un = with_code(fs, "unobservable-state");
  REQUIRE(un.size() == 1);
  CHECK(un[0]->severity == Severity::Warning);
  CHECK(un[0]->states == std::vector<StateId>{state(m, "S0"), state(m, "S1")});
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
  // Equal sets are listed once per pair, with the earlier state as `subset`.
  CHECK(r.unobservable.size() == 3);
  for (const auto& p : r.unobservable) {
    CHECK(p.equal);
    CHECK(p.subset < p.superset);
  }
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
    // Every ordered pair with a non-empty subset is reported exactly when set inclusion holds.
    for (StateId i : r.states)
      for (StateId j : r.states) {
        if (i == j || sets[static_cast<std::size_t>(i)].empty()) continue;
        const auto& a = sets[static_cast<std::size_t>(i)];
        const auto& b = sets[static_cast<std::size_t>(j)];
        bool sub = std::includes(b.begin(), b.end(), a.begin(), a.end());
        bool listed = std::any_of(r.unobservable.begin(), r.unobservable.end(), [&](const StatePair& p) {
          return (p.subset == i && p.superset == j) || (p.equal && p.subset == j && p.superset == i);
        });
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
