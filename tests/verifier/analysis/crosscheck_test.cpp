// The two independent methods agree: on random models the Monte Carlo interval covers the exact
// P(success/failure within K rounds) in about the proportion the confidence level promises.
#include "parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "support/RandomPopulation.hpp"
#include "verifier/analysis/Crosscheck.hpp"

#include <catch2/catch.hpp>


using namespace mrsc;

TEST_CASE("Monte Carlo intervals cover the exact values at about the nominal rate on random models", "[crosscheck]") {
  const int models = 60;
  int covered = 0, total = 0;
  for (std::uint64_t seed = 0; seed < models; ++seed) {
    Model m = test::random_model(seed);
    CrosscheckOptions o;
    o.simulation.trials = 4000;
    o.simulation.seed = 1000 + seed;
    o.simulation.max_rounds = 12;
    o.simulation.threads = 2;
    o.simulation.confidence = 0.95;
    CrosscheckResult r = crosscheck(m, o);
    REQUIRE(r.comparisons.size() == 2);
    for (const auto& c : r.comparisons) {
      ++total;
      covered += c.agree ? 1 : 0;
    }
  }
  // 120 comparisons at 95%: the number covered is (about) Binomial(120, 0.95), mean 114, sd 2.4;
  // fewer than 104 would be a 4-sigma event. (Comparisons within one model are correlated, which
  // widens this a little; the bound leaves room for that.) Too many misses means the engines differ.
  INFO(covered << " of " << total << " covered");
  CHECK(covered >= 104);
}


TEST_CASE("Monte Carlo intervals cover the exact values at about the nominal rate on random population worlds", "[crosscheck][population]") {
  const int models = 60;
  int covered = 0, total = 0;
  for (std::uint64_t seed = 0; seed < models; ++seed) {
    Model m = read_model_string(test::random_population_yaml(seed), "random").model;
    CrosscheckOptions o;
    o.simulation.trials = 4000;
    o.simulation.seed = 2000 + seed;
    o.simulation.max_rounds = 8;
    o.simulation.threads = 2;
    o.simulation.confidence = 0.95;
    CrosscheckResult r = crosscheck(m, o);
    REQUIRE(r.comparisons.size() == 2);
    for (const auto& c : r.comparisons) {
      ++total;
      covered += c.agree ? 1 : 0;
    }
  }
  // As above: Binomial(120, 0.95) has mean 114 and sd 2.4.
  INFO(covered << " of " << total << " covered");
  CHECK(covered >= 104);
}
