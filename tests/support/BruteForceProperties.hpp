// The brute-force evaluator of properties (docs/exact-analysis.md, "Properties"), for the tests only:
// every round from round_distribution (robot by robot, every order), its moments laid out from the text.
#pragma once

#include "support/BruteForce.hpp"
#include "mrsc/verifier/analysis/Property.hpp"

#include <gmpxx.h>

#include <optional>

namespace mrsc::test {

// The value of a property bound to the model, from the trial's first moment, exactly: the
// probability of its path formula, or for R{"rounds"} the expected rounds (nullopt when infinite).
// Shares no code with the engine's moment chain or its checker: it walks each round's moments in the
// order docs/semantics.md gives them and solves over the full system states (s, m_1..m_N).
// Throws InputError and LimitError as brute_force() does.
std::optional<mpq_class> brute_force_property(const Model& model, const Property& property, const BruteForceOptions& options = {});

// The same for several properties, exploring the system states once.
std::vector<std::optional<mpq_class>> brute_force_properties(const Model& model, const std::vector<Property>& properties,
                                                             const BruteForceOptions& options = {});

}  // namespace mrsc::test
