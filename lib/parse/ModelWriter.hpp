// Writes a Model back as an `mrsc/1` YAML file that read_model_string() reads to the same model.
// Rules are written in the dissertation's notation; probabilities exactly (decimal or fraction).
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>

namespace mrsc {

std::string write_model_yaml(const Model& model);

// One rule in the paper's notation, as in Tables 5.1-5.4: "Act(<x>, *, {c0}, <b>) = 1".
std::string rule_text(const Model& model, const IStateRule& rule);
std::string rule_text(const Model& model, const CommRule& rule);
std::string rule_text(const Model& model, const ActRule& rule);

// Quotes a name for YAML / rule text when needed ("<G RIGHT FLUSH R B>" stays as it is).
std::string display_name(const std::string& name);

}  // namespace mrsc
