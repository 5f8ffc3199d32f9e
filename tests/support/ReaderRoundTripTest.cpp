// The test support against the reader: the example files give the brute-force values of the issue,
// and every random model is accepted by the reader and evaluates the same after a write/read trip.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "support/BruteForce.hpp"
#include "support/RandomModel.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace mrsc::test {
namespace {

mpq_class success_with(const std::string& example, int robots) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/" + example).model;
  m.robots = robots;
  return brute_force(m).success;
}

}  // namespace

TEST_CASE("The aliasing example files give the issue's success probabilities", "[brute][reader]") {
  CHECK(success_with("stateless.yaml", 1) == mpq_class(1, 2));
  CHECK(success_with("stateless.yaml", 2) == mpq_class(1, 4));
  CHECK(success_with("internal-state.yaml", 1) == 1);
  CHECK(success_with("internal-state.yaml", 2) == mpq_class(2, 3));
  CHECK(success_with("internal-state.yaml", 3) == mpq_class(3, 7));
  CHECK(success_with("communication.yaml", 2) == mpq_class(2, 3));
  CHECK(success_with("communication.yaml", 3) == mpq_class(3, 7));
}

TEST_CASE("The reader accepts every random model and the written model evaluates the same", "[random][reader]") {
  for (int seed = 0; seed < 50; ++seed) {
    INFO("seed " << seed);
    const Model original = random_model(static_cast<std::uint64_t>(seed));
    const std::string yaml = write_model_yaml(original);
    INFO(yaml);
    ReadResult read;
    REQUIRE_NOTHROW(read = read_model_string(yaml, "random.yaml"));
    const Model& copy = read.model;
    REQUIRE(copy.state_count() == original.state_count());
    for (StateId s = 0; s < original.state_count(); ++s) CHECK(copy.state_name(s) == original.state_name(s));
    BruteForceOptions options;
    options.horizon = 5;
    const BruteForceResult a = brute_force(original, options), b = brute_force(copy, options);
    CHECK(a.success == b.success);
    CHECK(a.failure == b.failure);
    CHECK(a.stuck == b.stuck);
    CHECK(a.reach == b.reach);
    CHECK(a.terminal == b.terminal);
    CHECK(a.success_within == b.success_within);
    CHECK(a.expected_rounds == b.expected_rounds);
  }
}

}  // namespace mrsc::test
