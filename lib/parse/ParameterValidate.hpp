// The parameter checks of docs/model-format.md ("Parameters"): every probability in [0, 1] and every
// distribution summing right at the current point and over the whole declared range; --param values.
#pragma once

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <gmpxx.h>

#include <optional>

#include <string>
#include <vector>

namespace mrsc {

// Every probability of the model lies in [0, 1] at the current parameter point (the reader checks
// literals as it reads them; after set_parameter_values the expressions need it again).
void check_probabilities_at_point(const Model& model);

// Over the declared ranges (parameters with a range vary over it, the others stay at their value):
// every expression-bearing probability stays in [0, 1], every outcome distribution sums to 1 and every
// observation distribution to at most 1 (within the 1e-9 tolerance). Throws InputError naming a point
// that breaks it; appends a warning when neither a proof nor a counterexample was found.
void validate_parameter_ranges(const Model& model, std::vector<Diagnostic>& warnings);

// Where the file writes the probability `p` (a pointer into `model`, as for_each_probability gives it)
// and the name messages give it, "O(S1, <FLUSH B R>)"; nullopt for a probability no file line holds.
struct ProbabilitySite {
  SourceLoc loc;
  std::string what;
};
std::optional<ProbabilitySite> probability_site(const Model& model, const Probability* p);

// One --param NAME=VALUE setting.
struct ParameterSetting {
  std::string name;
  mpq_class value;
};

// Sets the named parameters (unknown name, a name given twice, or a value outside the declared range:
// InputError naming it), re-evaluates every expression and re-validates the model at the new point.
void apply_parameter_settings(Model& model, const std::vector<ParameterSetting>& settings);

// `e` at its file:line, saying which --param values broke the model: "... (with --param a=1/2, b=0.3)".
InputError blamed_on_settings(const InputError& e, const std::vector<ParameterSetting>& settings);

// "misread=0.3, p_slip=1/50": a parameter point as messages show it (only the ids listed).
std::string point_text(const Model& model, const std::vector<mpq_class>& point, const std::vector<int>& ids);

}  // namespace mrsc
