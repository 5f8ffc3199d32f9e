// Fuzz target: the property parser of `mrsc query` (verifier/analysis, parse_property) on arbitrary text.
// An InputError is expected for bad input; a property that parses must re-parse from its normal form to the same form.
#include "FuzzTarget.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/Property.hpp"

#include <string>

int mrsc::fuzz::property_parser(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Property property;
  try {
    property = parse_property(text, "<fuzz>");
  } catch (const InputError& e) {
    if (e.message().empty()) throw FuzzFinding("an InputError without a message");
    return 0;
  }
  const std::string normal = to_string(property);
  Property again;
  try {
    again = parse_property(normal, "<normal form>");
  } catch (const InputError& e) {
    throw FuzzFinding("the normal form '" + normal + "' of a parsed property does not parse: " + e.what());
  }
  if (to_string(again) != normal) throw FuzzFinding("the normal form '" + normal + "' is not stable: '" + to_string(again) + "'");
  return 0;
}

MRSC_FUZZ_ENTRY(property_parser)
