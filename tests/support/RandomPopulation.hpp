// Small random population worlds (docs/model-format.md, "Population worlds") as model-file text,
// reproducible by seed, for the engines against the brute force: 2-3 roles, 2-3 robots.
#pragma once

#include <cstdint>
#include <string>

namespace mrsc::test {

// The same seed gives the same text on every platform. The model is valid: the reader accepts it.
std::string random_population_yaml(std::uint64_t seed);

}  // namespace mrsc::test
