// The enclosure of a rule or world probability over the parameter box of the interval chain
// (Interval.hpp): a literal's exact value, or an expression's outward-rounded range.
#include "mrsc/verifier/chain/Interval.hpp"

namespace mrsc {

Interval prob_interval(const Probability& p) {
  return enclose(p.exact());
}

}  // namespace mrsc
