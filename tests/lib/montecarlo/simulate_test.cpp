// simulate() against values computed by hand: the aliasing models of the issue inside 99.9%
// intervals, timeouts, reach, mean rounds, thread invariance, the stopping rules, and coverage.
#include "support/AliasingModels.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/Simulate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <thread>

using namespace mrsc;
using namespace mrsc::mc;

namespace {

SimulationOptions trials(std::uint64_t n, std::uint64_t seed = 1, int threads = 2) {
  SimulationOptions o;
  o.trials = n;
  o.seed = seed;
  o.threads = threads;
  o.confidence = 0.999;
  return o;
}

bool inside(const ProportionInterval& ci, double p) { return ci.low <= p && p <= ci.high; }

// Every field but the wall-clock time, compared bit for bit.
void require_identical(const SimulationResult& a, const SimulationResult& b) {
  auto bits = [](double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
  };
  CHECK(a.trials == b.trials);
  CHECK(a.successes == b.successes);
  CHECK(a.failures == b.failures);
  CHECK(a.timeouts == b.timeouts);
  CHECK(a.stuck == b.stuck);
  CHECK(a.reached == b.reached);
  CHECK(a.ended_in == b.ended_in);
  CHECK(a.rounds_simulated == b.rounds_simulated);
  CHECK(a.rounds.count == b.rounds.count);
  CHECK(bits(a.rounds.mean) == bits(b.rounds.mean));
  CHECK(bits(a.rounds.low) == bits(b.rounds.low));
  CHECK(bits(a.p_success.low) == bits(b.p_success.low));
  CHECK(bits(a.p_success.high) == bits(b.p_success.high));
  CHECK(bits(a.p_failure.high) == bits(b.p_failure.high));
}

}  // namespace

TEST_CASE("the issue's aliasing models: hand-computed P(success) lies in the 99.9% interval of 10^5 trials", "[simulate]") {
  struct Case {
    const char* controller;
    Model (*make)(int);
    int robots;
    double p;
  };
  const Case cases[] = {
      {"stateless", test::stateless, 1, 1.0 / 2},      {"stateless", test::stateless, 2, 1.0 / 4},
      {"internal state", test::internal_state, 1, 1.0}, {"internal state", test::internal_state, 2, 2.0 / 3},
      {"internal state", test::internal_state, 3, 3.0 / 7}, {"communication", test::communication, 2, 2.0 / 3},
      {"communication", test::communication, 3, 3.0 / 7},
  };
  for (const Case& c : cases) {
    INFO(c.controller << ", " << c.robots << " robots, P(success) = " << c.p);
    const SimulationResult r = simulate(c.make(c.robots), trials(100000));
    CHECK(r.trials == 100000);
    CHECK(r.successes + r.failures + r.timeouts == r.trials);
    CHECK(r.timeouts == 0);
    CHECK(inside(r.p_success, c.p));
    CHECK(inside(r.p_failure, 1.0 - c.p));
    CHECK(r.p_success.estimate == static_cast<double>(r.successes) / 100000.0);
    CHECK(r.p_success.confidence == 0.999);
  }
}

TEST_CASE("the communication model is stuck with one robot: every trial times out", "[simulate]") {
  const SimulationResult r = simulate(test::communication(1), trials(100000));
  CHECK(r.timeouts == 100000);
  CHECK(r.stuck == 100000);
  CHECK(r.successes == 0);
  CHECK(r.failures == 0);
  CHECK(r.p_success.low == 0.0);
  CHECK(r.rounds.count == 0);
  CHECK(std::isnan(r.rounds.mean));
  // Both states are reached (S0 -> S1 always happens), the terminal never.
  const Model m = test::communication(1);
  CHECK(r.reach_fraction(test::state(m, "S1")) == 1.0);
  CHECK(r.reach_fraction(test::state(m, "S2")) == 0.0);
}

TEST_CASE("with --max-rounds K the estimates are of success and failure within K rounds", "[simulate]") {
  // Stateless, one robot: round 1 moves to S1 or fails (1/2 each); each later round succeeds with
  // 1/2. So P(success within K) = (1 - 2^-(K-1)) / 2, P(timeout) = 2^-K.
  const int k = GENERATE(1, 3, 6);
  SimulationOptions o = trials(100000);
  o.max_rounds = k;
  const SimulationResult r = simulate(test::stateless(1), o);
  INFO("K = " << k);
  CHECK(inside(r.p_success, (1.0 - std::ldexp(1.0, -(k - 1))) / 2));
  CHECK(inside(r.p_failure, 0.5));
  CHECK(inside(r.p_timeout, std::ldexp(1.0, -k)));
  CHECK(r.stuck == 0);
  CHECK(r.p_timeout.estimate == static_cast<double>(r.timeouts) / static_cast<double>(r.trials));
  CHECK(r.max_rounds == k);
}

TEST_CASE("reach counts mid-round states and terminal states: the worked example", "[simulate]") {
  // Two stateless robots: S1 is reached when both see <y> (1/4: S0 -> S1, then the second <a> fails
  // in S1) or when one sees <y> and its <a> is applied first (1/4: then <b> succeeds). 1/2 in all.
  const Model m = test::stateless(2);
  const SimulationResult r = simulate(m, trials(100000));
  const StateId s0 = test::state(m, "S0"), s1 = test::state(m, "S1"), s2 = test::state(m, "S2");
  CHECK(r.reach_fraction(s0) == 1.0);
  CHECK(inside(wilson(r.reached[static_cast<std::size_t>(s1)], r.trials, 0.999), 0.5));
  CHECK(r.reached[static_cast<std::size_t>(s2)] == r.successes);
  CHECK(r.ended_in[static_cast<std::size_t>(s2)] == r.successes);
  CHECK(r.ended_in[static_cast<std::size_t>(s0)] == 0);
  CHECK(r.terminal_fraction(s2) == r.p_success.estimate);
  // Every trial ends in round 1.
  CHECK(r.rounds.mean == 1.0);
  CHECK(r.rounds_simulated == r.trials);
}

TEST_CASE("mean rounds to end: the stateless robot alone needs 2 rounds on average", "[simulate]") {
  // Failure in round 1 (1/2); success after 1 + Geometric(1/2) rounds, mean 3 (1/2): mean 2.
  const SimulationResult r = simulate(test::stateless(1), trials(100000));
  CHECK(r.rounds.has_interval);
  CHECK(r.rounds.count == r.successes + r.failures);
  CHECK(r.rounds.low <= 2.0);
  CHECK(2.0 <= r.rounds.high);
  CHECK(r.rounds.high - r.rounds.low < 0.05);
}

TEST_CASE("the same seed gives bit-identical results on 1, 2 and 5 threads", "[simulate]") {
  const Model m = test::internal_state(3);
  SECTION("a fixed number of trials") {
    SimulationOptions o = trials(20011, 42, 1);
    o.max_rounds = 7;  // some timeouts too
    const SimulationResult one = simulate(m, o);
    o.threads = 2;
    const SimulationResult two = simulate(m, o);
    o.threads = 5;
    const SimulationResult five = simulate(m, o);
    require_identical(one, two);
    require_identical(one, five);
    CHECK(one.timeouts > 0);
    o.seed = 43;
    CHECK(simulate(m, o).successes != one.successes);
  }
  SECTION("the paper rule") {
    SimulationOptions o = trials(1, 42, 1);
    o.stop = StopRule::Paper;
    o.precision = 1e-4;
    const SimulationResult one = simulate(m, o);
    o.threads = 2;
    const SimulationResult two = simulate(m, o);
    o.threads = 5;
    const SimulationResult five = simulate(m, o);
    require_identical(one, two);
    require_identical(one, five);
    CHECK(one.trials % kPaperBatch == 0);
    CHECK(one.trials >= 2 * kPaperBatch);
  }
  SECTION("runs at the same time share the pooled threads and still give one run's numbers") {
    // Two simulate() calls on two threads at once take their workers from WorkerPool together.
    SimulationOptions o = trials(20011, 42, 3);
    const SimulationResult alone = simulate(m, o);
    SimulationResult a, b;
    std::thread other([&] { a = simulate(m, o); });
    b = simulate(m, o);
    other.join();
    require_identical(alone, a);
    require_identical(alone, b);
  }
}

TEST_CASE("a precision target (--precision) runs the Hoeffding number of trials, and the interval is no wider than E", "[simulate]") {
  SimulationOptions o;
  o.stop = StopRule::Hoeffding;
  o.precision = 0.01;
  o.confidence = 0.95;
  o.threads = 2;
  const SimulationResult r = simulate(test::stateless(2), o);
  CHECK(r.trials == 18445);
  CHECK(r.trials == hoeffding_trials(0.01, 0.95));
  CHECK(r.p_success.high - r.p_success.low <= 2 * 0.01);
  CHECK(r.precision == 0.01);
  CHECK(r.stop == StopRule::Hoeffding);
}

TEST_CASE("the paper rule stops once the estimate settles, at a multiple of its batch", "[simulate]") {
  SimulationOptions o;
  o.stop = StopRule::Paper;
  o.precision = 1e-3;
  o.threads = 2;
  const SimulationResult r = simulate(test::bernoulli("3/10"), o);
  CHECK(r.trials % kPaperBatch == 0);
  // The change between checks is at most 1/k after k batches, so it stops by 1/epsilon + 1 batches.
  CHECK(r.trials <= (1000 + 1) * kPaperBatch);
  CHECK(r.stop == StopRule::Paper);
}

TEST_CASE("Wilson and Clopper-Pearson intervals of simulated runs cover a known p at their exact rate", "[simulate]") {
  // 1000 runs of 100 trials on a model with P(success) = 3/10 exactly. The procedure's exact coverage
  // c is a binomial sum; the number of covering runs is Binomial(1000, c) if the engine samples
  // correctly, so it must lie within 4.5 standard deviations of 1000 c.
  const Model m = test::bernoulli("3/10");
  const double p = 0.3;
  const int n = 100, runs = 1000;
  for (IntervalMethod method : {IntervalMethod::Wilson, IntervalMethod::ClopperPearson}) {
    double exact = 0.0;
    for (int k = 0; k <= n; ++k) {
      const ProportionInterval ci = proportion_interval(method, static_cast<std::uint64_t>(k), n, 0.95);
      if (ci.low <= p && p <= ci.high)
        exact += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                          (n - k) * std::log(1 - p));
    }
    int covered = 0;
    for (int seed = 1; seed <= runs; ++seed) {
      SimulationOptions o = trials(n, static_cast<std::uint64_t>(seed), 1);
      o.confidence = 0.95;
      o.interval = method;
      covered += inside(simulate(m, o).p_success, p) ? 1 : 0;
    }
    INFO(method_name(method) << ": exact coverage " << exact << ", covered " << covered << " of " << runs);
    CHECK(exact > 0.93);
    CHECK(std::fabs(covered - runs * exact) <= 4.5 * std::sqrt(runs * exact * (1 - exact)));
  }
}

TEST_CASE("invalid simulation options are input errors naming the option", "[simulate]") {
  const Model m = test::stateless(1);
  auto message = [&](SimulationOptions o) {
    try {
      simulate(m, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SimulationOptions o;
  o.trials = 0;
  CHECK_THAT(message(o), Catch::Contains("--trials"));
  o = {};
  o.confidence = 1.0;
  CHECK_THAT(message(o), Catch::Contains("--confidence"));
  o = {};
  o.max_rounds = 0;
  CHECK_THAT(message(o), Catch::Contains("--max-rounds"));
  o = {};
  o.threads = -1;
  CHECK_THAT(message(o), Catch::Contains("--threads"));
  o = {};
  o.stop = StopRule::Hoeffding;
  o.precision = 1e-9;
  CHECK_THAT(message(o), Catch::Contains("10^12"));
  o = {};
  o.stop = StopRule::Paper;
  o.precision = 0.0;
  CHECK_THAT(message(o), Catch::Contains("--precision"));
  Model no_controller = m;
  no_controller.controller.reset();
  CHECK_THROWS_AS(simulate(no_controller, SimulationOptions{}), InputError);
}

// Issue 12: long runs stop on request with what they did, and --threads is clamped.
TEST_CASE("a simulation asked to stop ends with the trials done so far, counted consistently and marked", "[montecarlo][stop]") {
  StopCondition::reset_signals();
  StopCondition stop;
  stop.set_time_limit(0.3);
  SimulationOptions o = trials(kMaxTrials, 1, 2);
  o.stop_condition = &stop;
  const SimulationResult r = simulate(test::internal_state(3), o);
  CHECK(r.interrupted);
  CHECK_FALSE(r.interrupted_by_signal);
  CHECK(r.trials > 0);
  CHECK(r.trials < kMaxTrials);
  CHECK(r.successes + r.failures + r.timeouts == r.trials);
  CHECK_THAT(r.stopped_by, Catch::Contains("time limit of 0.3 s") && Catch::Contains(std::to_string(r.trials) + " trials done"));
  // Not asked to stop: the run is whole and not marked.
  CHECK_FALSE(simulate(test::internal_state(3), trials(1000)).interrupted);
}

TEST_CASE("more threads than 4 per hardware thread are clamped, with the same results", "[montecarlo][threads]") {
  const SimulationResult many = simulate(test::internal_state(3), trials(2000, 7, 1024));
  CHECK(many.threads <= max_threads());
  const SimulationResult two = simulate(test::internal_state(3), trials(2000, 7, 2));
  CHECK(many.successes == two.successes);
  CHECK(many.rounds_simulated == two.rounds_simulated);
}
