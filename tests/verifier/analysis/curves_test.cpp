// The curves over time (docs/semantics.md, "Curves over time") three ways: the exact chains against
// analyze and a hand derivation, Monte Carlo against the exact curves, the mean-field recursion
// against its hand derivation and as the limit of the exact curves for growing N.
#include "mrsc/montecarlo/SimulateCurves.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomPopulation.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Curves.hpp"
#include "mrsc/verifier/analysis/MeanField.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mrsc;

namespace {

// Red robots that see no Yellow among the two robots they look at switch with probability 1/2;
// the task is done when half the robots forage Yellow.
std::string two_roles(int robots) {
  return "format: mrsc/1\nrobots: " + std::to_string(robots) + R"yaml(
world:
  kind: population
  roles: [Red, Yellow]
  view: {others: 2}
  observations:
    "<no-yellow>": {self: Red, Yellow: "= 0%"}
  actions:
    "<R_Yellow>": {switch: Yellow, p: 1/2}
task:
  states:
    A: {Red: 100%}
    B: {Red: 50%, Yellow: 50%}
  start: A
  terminal: [B]
  edges: [[A, B]]
controller:
  act:
    - "Act(<no-yellow>, *, {}, <R_Yellow>)"
)yaml";
}

Model load(const std::string& text) { return read_model_string(text, "test.yaml").model; }

}  // namespace

TEST_CASE("The exact curves end where analyze's reach and horizon are", "[curves]") {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Model m = load(test::random_population_yaml(seed));
    INFO("seed " << seed);
    const long K = 6;
    const Curves c = exact_curves(m, K, BuildOptions{});
    AnalysisOptions o;
    o.horizon = K;
    const AnalysisResult a = analyze(m, o);
    CHECK(c.success[K] == Approx(a.horizon->p_success.value).margin(1e-12));
    CHECK(c.failure[K] == Approx(a.horizon->p_failure.value).margin(1e-12));
    for (StateId s = 0; s < m.state_count(); ++s) {
      // Reached by round K is at most reached ever, and reached at all when the trial has ended.
      CHECK(c.reached[static_cast<std::size_t>(s)][K] <= a.reach[static_cast<std::size_t>(s)].value + 1e-12);
      for (long t = 1; t <= K; ++t) CHECK(c.reached[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)] >= c.reached[static_cast<std::size_t>(s)][static_cast<std::size_t>(t - 1)]);
    }
    // The shares are a distribution in every round.
    for (long t = 0; t <= K; ++t) {
      double total = 0.0;
      for (const auto& r : c.share_mean) total += r[static_cast<std::size_t>(t)];
      CHECK(total == Approx(1.0).margin(1e-12));
    }
  }
}

TEST_CASE("The exact and mean-field shares follow the hand-derived first rounds", "[curves]") {
  const Model m = load(two_roles(4));
  // One round from all Red: every robot sees no Yellow and switches with 1/2: E[Yellow] = 1/2.
  const Curves c = exact_curves(m, 2, BuildOptions{});
  CHECK(c.share_mean[1][1] == Approx(0.5).margin(1e-15));
  CHECK(c.share_sd[1][1] == Approx(0.25).margin(1e-15));  // Binomial(4, 1/2) / 4
  // The limit: y' = y + (1 - y) (1 - y)^2 / 2.
  const MeanFieldCurves f = mean_field(m, 3);
  double y = 0.0;
  for (int t = 1; t <= 3; ++t) {
    y = y + (1 - y) * (1 - y) * (1 - y) / 2;
    CHECK(f.share[1][static_cast<std::size_t>(t)] == Approx(y).margin(1e-14));
  }
}

TEST_CASE("The mean-field shares are the limit of the exact ones as N grows", "[curves]") {
  const long T = 8;
  const MeanFieldCurves f = mean_field(load(two_roles(10)), T);
  double previous = 1.0;
  for (int n : {10, 40, 160}) {
    const Curves c = exact_curves(load(two_roles(n)), T, BuildOptions{});
    double gap = 0.0;
    for (long t = 0; t <= T; ++t) gap = std::max(gap, std::fabs(c.share_mean[1][static_cast<std::size_t>(t)] - f.share[1][static_cast<std::size_t>(t)]));
    INFO(n << " robots: largest gap " << gap);
    CHECK(gap < previous);
    previous = gap;
  }
  CHECK(previous < 0.01);
}

TEST_CASE("Monte Carlo curves cover the exact ones and do not depend on the number of threads", "[curves]") {
  const Model m = load(test::random_population_yaml(3));
  const long T = 5;
  const Curves c = exact_curves(m, T, BuildOptions{});
  mc::CurveOptions o;
  o.trials = 4000;
  o.rounds = T;
  o.seed = 9;
  o.threads = 1;
  const mc::McCurves one = mc::simulate_curves(m, o);
  o.threads = 3;
  const mc::McCurves three = mc::simulate_curves(m, o);
  CHECK(one.share_mean == three.share_mean);
  CHECK(one.reached == three.reached);
  int covered = 0, total = 0;
  for (std::size_t r = 0; r < c.share_mean.size(); ++r)
    for (long t = 1; t <= T; ++t) {
      const auto k = static_cast<std::size_t>(t);
      ++total;
      covered += std::fabs(one.share_mean[r][k] - c.share_mean[r][k]) <= one.share_half_width[r][k] + 1e-12;
      CHECK(one.share_sd[r][k] == Approx(c.share_sd[r][k]).margin(0.05));
    }
  INFO(covered << " of " << total);
  CHECK(covered >= total * 8 / 10);
}
