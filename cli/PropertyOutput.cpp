// Implementation of cli/PropertyOutput.hpp: the text and JSON shapes of property results.
#include "PropertyOutput.hpp"

#include "Output.hpp"

#include "mrsc/model/Errors.hpp"

#include <cstdio>

namespace mrsc::cli {
namespace {

}  // namespace

void print_properties(const std::vector<Property>& properties, const QueryResult& result) {
  std::size_t width = 0;
  for (const auto& p : properties) width = std::max(width, to_string(p).size());
  width = std::min<std::size_t>(width, 60);
  for (std::size_t i = 0; i < properties.size(); ++i) {
    const Property& p = properties[i];
    const PropertyValue& v = result.values[i];
    std::string value = v.infinite ? "infinity" : number_text(v.value.value);
    std::string shown;
    if (v.verdict) shown = std::string(*v.verdict ? "true" : "false") + "   (" + value + ")";
    else {
      shown = value;
      if (v.value.exact) {
        std::string q = v.value.exact->get_str();
        shown += q.size() <= 60 ? "   (exactly " + q + ")" : "   (exactly a fraction of " + std::to_string(q.size() - 1) + " digits: see --json)";
      }
      if (v.infinite) shown += "   (the target is missed with positive probability)";
    }
    std::printf("  %-*s  %s\n", static_cast<int>(width), to_string(p).c_str(), shown.c_str());
  }
}

int verdict_exit_code(const QueryResult& result) {
  for (const auto& v : result.values)
    if (v.verdict && !*v.verdict) return 1;
  return 0;
}

}  // namespace mrsc::cli
