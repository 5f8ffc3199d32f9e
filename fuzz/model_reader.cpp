// Fuzz target: the model reader (lib/parse, read_model_string) on arbitrary bytes as an mrsc/1 file.
// An InputError is the expected answer to bad input; any other exception, crash or sanitizer report is a finding.
#include "FuzzTarget.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <string>

int mrsc::fuzz::model_reader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    ReadResult result = read_model_string(text, "<fuzz>");
    for (const Diagnostic& d : result.warnings) (void)d.str();
  } catch (const InputError& e) {
    if (e.message().empty()) throw FuzzFinding("an InputError without a message");
  }
  return 0;
}

MRSC_FUZZ_ENTRY(model_reader)
