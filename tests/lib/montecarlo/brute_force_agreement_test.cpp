// The Monte Carlo engine against the independent exact evaluator of tests/support (BruteForce.cpp)
// on random models: P(success/failure within K rounds), reach, terminal states and mean rounds.
#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/Simulate.hpp"
#include "support/BruteForce.hpp"
#include "support/RandomModel.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace mrsc;
using namespace mrsc::mc;
using namespace mrsc::test;

namespace {

// Wide enough that the ~10^3 comparisons below would all pass by chance with probability > 0.99.
constexpr double kConfidence = 1.0 - 1e-5;

bool inside(const ProportionInterval& ci, const mpq_class& p) { return ci.low <= p.get_d() && p.get_d() <= ci.high; }

}  // namespace

TEST_CASE("Monte Carlo estimates agree with the exact brute-force evaluator on random models", "[simulate][brute-force]") {
  constexpr int kHorizon = 8;
  std::set<Feature> covered;
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 80 && checked < 40; ++seed) {
    const Model m = random_model(seed);
    BruteForceOptions bo;
    bo.horizon = kHorizon;
    bo.max_states = 3000;
    bo.max_branches = 200000;
    BruteForceResult exact;
    try {
      exact = brute_force(m, bo);
    } catch (const LimitError&) {
      continue;  // too large to enumerate; not a Monte Carlo question
    }
    ++checked;
    for (Feature f : model_features(m)) covered.insert(f);
    INFO("random model " << seed << " (" << m.robots << " robots, " << m.state_count() << " task states)");

    SimulationOptions o;
    o.trials = 10000;
    o.seed = seed;
    o.threads = 2;
    o.confidence = kConfidence;
    o.max_rounds = kHorizon;
    const SimulationResult within = simulate(m, o);
    CHECK(inside(within.p_success, exact.success_within[kHorizon]));
    CHECK(inside(within.p_failure, exact.failure_within[kHorizon]));

    o.max_rounds = 1000;
    const SimulationResult r = simulate(m, o);
    CHECK(inside(r.p_success, exact.success));
    CHECK(inside(r.p_failure, exact.failure));
    for (StateId s = 0; s < m.state_count(); ++s) {
      INFO("state " << m.state_name(s));
      const auto i = static_cast<std::size_t>(s);
      CHECK(inside(wilson(r.reached[i], r.trials, kConfidence), exact.reach[i]));
      if (m.task.is_terminal(s)) CHECK(inside(wilson(r.ended_in[i], r.trials, kConfidence), exact.terminal[i]));
    }
    if (exact.expected_rounds && r.timeouts == 0 && r.rounds.has_interval && r.rounds.high > r.rounds.low) {
      const double e = exact.expected_rounds->get_d();
      CHECK(r.rounds.low <= e);
      CHECK(e <= r.rounds.high);
    }
  }
  CHECK(checked >= 30);
  // The random models exercise the parts of a round where an engine most easily goes wrong.
  for (Feature f : {Feature::Robots1, Feature::Robots2, Feature::Robots3, Feature::InternalState, Feature::Communication,
                    Feature::SeveralMessagesNeeded, Feature::FallThrough, Feature::NothingObserved,
                    Feature::ProbabilisticOutcome, Feature::StayOutcome, Feature::SelfOutcome, Feature::FailOutcome,
                    Feature::NonEdgeOutcome, Feature::UnlistedFail, Feature::UnlistedStay, Feature::DeadState}) {
    INFO("feature " << feature_name(f));
    CHECK(covered.count(f) == 1);
  }
}
