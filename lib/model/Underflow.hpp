// Probabilities of a model that doubles cannot hold: positive but below the smallest normal double
// (about 2.2e-308), so the double engines see 0 or a value with lost digits (issue 12, defect 4).
#pragma once

#include "mrsc/model/Model.hpp"

#include <optional>
#include <string>

namespace mrsc {

struct TinyProbability {
  SourceLoc loc;     // where it is written
  std::string what;  // "O(S0, <x>)", "P(S0, <a>, S1)", "Act rule 2"
  std::string text;  // its exact value, as written back ("1e-400" reads back as 1/10^400)
  // "stuck.yaml:8:24: O(S0, <x>) = 1e-400 is below the smallest normal double (2.2e-308)".
  std::string str() const;
};

// The first such probability in file order (observations, then outcomes, then the rules), or none.
std::optional<TinyProbability> first_tiny_probability(const Model& model);

}  // namespace mrsc
