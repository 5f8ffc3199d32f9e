// Fuzz target: the construction layout reader (lib/construction, read_layout_string, mrsc-construction/1).
// An InputError is the expected answer to bad input; any other exception, crash or sanitizer report is a finding.
#include "FuzzTarget.hpp"

#include "mrsc/construction/Layout.hpp"
#include "mrsc/model/Errors.hpp"

#include <string>

int mrsc::fuzz::layout_reader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    construction::Layout layout = construction::read_layout_string(text, "<fuzz>");
    (void)layout;
  } catch (const InputError& e) {
    if (e.message().empty()) throw FuzzFinding("an InputError without a message");
  }
  return 0;
}

MRSC_FUZZ_ENTRY(layout_reader)
