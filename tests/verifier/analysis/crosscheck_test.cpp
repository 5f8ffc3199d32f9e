// The two independent methods agree: on random models the Monte Carlo interval covers the exact
// P(success/failure within K rounds) in about the proportion the confidence level promises.
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "support/RandomPopulation.hpp"
#include "mrsc/verifier/analysis/Crosscheck.hpp"

#include <catch2/catch.hpp>


using namespace mrsc;

namespace {

// How many of the 2 x 60 comparisons (P(success/failure within K)) of 60 models cover the exact value.
template <class MakeModel>
int covered_of_120(MakeModel make, std::uint64_t seed_base, int max_rounds) {
  int covered = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    CrosscheckOptions o;
    o.simulation.trials = 4000;
    o.simulation.seed = seed_base + seed;
    o.simulation.max_rounds = max_rounds;
    o.simulation.threads = 2;
    o.simulation.confidence = 0.95;
    CrosscheckResult r = crosscheck(make(seed), o);
    REQUIRE(r.comparisons.size() == 2);
    for (const auto& c : r.comparisons) covered += c.agree ? 1 : 0;
  }
  return covered;
}

}  // namespace

// 120 comparisons at 95%: the number covered is (about) Binomial(120, 0.95), mean 114, sd 2.4; fewer
// than 104 would be a 4-sigma event. (Comparisons within one model are correlated, which widens this
// a little; the bound leaves room for that.) Too many misses means the engines differ.
TEST_CASE("Monte Carlo intervals cover the exact values at about the nominal rate on random models", "[crosscheck]") {
  const int covered = covered_of_120([](std::uint64_t seed) { return test::random_model(seed); }, 1000, 12);
  INFO(covered << " of 120 covered");
  CHECK(covered >= 104);
}

TEST_CASE("Monte Carlo intervals cover the exact values at about the nominal rate on random population worlds", "[crosscheck][population]") {
  const int covered =
      covered_of_120([](std::uint64_t seed) { return read_model_string(test::random_population_yaml(seed), "random").model; }, 2000, 8);
  INFO(covered << " of 120 covered");
  CHECK(covered >= 104);
}
