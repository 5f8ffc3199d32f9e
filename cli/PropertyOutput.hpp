// What `mrsc query` and `mrsc analyze --property` share: reading the properties given, printing each
// result as a line or as JSON, and the exit code of verdicts (1 when a bound does not hold).
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/verifier/analysis/PropertyCheck.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mrsc::cli {

// One line per property: its normal form, then the value (with the exact fraction), or the verdict.
void print_properties(const std::vector<Property>& properties, const QueryResult& result);

// load_properties and properties_json (the JSON shape) are the facade's (api/Facade.hpp, api/Json.hpp).

// 1 when some verdict is false (a finding), else 0.
int verdict_exit_code(const QueryResult& result);

}  // namespace mrsc::cli
