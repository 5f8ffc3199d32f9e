// The enclosure of a rule or world probability over the parameter box of the interval chain
// (Interval.hpp): a literal's exact value, or an expression's outward-rounded range.
#include "mrsc/verifier/chain/Interval.hpp"

#include "mrsc/model/Errors.hpp"

#include <stdexcept>

namespace mrsc {

Interval prob_interval(const Probability& p) {
  const ParameterBox* box = current_parameter_box();
  const Expression* e = p.expression();
  if (!e || !box || box->named.empty()) return enclose(p.exact());
  try {
    const ParamInterval r = e->range(box->named);
    return Interval(r.low, r.high);
  } catch (const std::domain_error&) {
    throw InputError("the probability '" + e->text() + "' divides by an interval that contains 0 over the parameter box");
  }
}

}  // namespace mrsc
