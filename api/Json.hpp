// The --json objects of the commands, built from the facade's reports (api/Facade.hpp). Separate
// from the facade so that nlohmann/json stays out of its public header: only cli/ and python/ include it.
#pragma once

#include "mrsc/api/Facade.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mrsc {

// A command's --json output: indented, and a byte of a file name that is not UTF-8 replaced rather
// than an exception (model text is UTF-8, the reader checks; file names come from the shell).
template <class Json>
std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace);
}

nlohmann::json check_json(const CheckReport& report);
nlohmann::json analyze_json(const AnalyzeReport& report);
nlohmann::ordered_json simulation_json(const ModelSummary& model, const mc::SimulationResult& result);
struct SynthesizeReport;  // api/Synthesize.hpp
struct CrosscheckReport;  // api/Crosscheck.hpp
struct ExportReport;      // api/Export.hpp
nlohmann::ordered_json export_json(const ExportReport& report);
nlohmann::ordered_json crosscheck_json(const CrosscheckReport& report);
nlohmann::json synthesize_json(const SynthesizeReport& report);

// [{"property", "value", "exact", "infinite", "verdict"}, ...]
nlohmann::json properties_json(const std::vector<Property>& properties, const QueryResult& result);
// "Act(...) = 1 --[...]--> S2 ... --> fail": a failure path as --explain prints it.
std::string path_text(const Model& m, const FailurePath& p);
// How a Monte Carlo run stopped, in words (the text table and "stop.description" of the JSON).
std::string stop_description(const mc::SimulationResult& r);

}  // namespace mrsc
