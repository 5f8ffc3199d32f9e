// What `mrsc query` and `mrsc analyze --property` share: reading the properties given, printing each
// result as a line or as JSON, and the exit code of verdicts (1 when a bound does not hold).
#pragma once

#include "mrsc/verifier/analysis/PropertyCheck.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mrsc::cli {

// Parses the command-line properties ("<property 1>", ...) and those of a properties file, and binds
// them to the model. Throws InputError (source:line:column) for the first one that is wrong.
std::vector<Property> load_properties(const Model& model, const std::vector<std::string>& texts, const std::string& file);

// One line per property: its normal form, then the value (with the exact fraction), or the verdict.
void print_properties(const std::vector<Property>& properties, const QueryResult& result);

// [{"property", "value", "exact", "infinite", "verdict"}, ...]
nlohmann::json properties_json(const std::vector<Property>& properties, const QueryResult& result);

// 1 when some verdict is false (a finding), else 0.
int verdict_exit_code(const QueryResult& result);

}  // namespace mrsc::cli
