// Reads and validates an `mrsc/1` model file (docs/model-format.md) into the plain Model.
// Every problem is an InputError naming file:line:column; warnings are returned, not printed.
#pragma once

#include "mrsc/model/Files.hpp"
#include "mrsc/model/Model.hpp"

#include <string>
#include <vector>

namespace mrsc {

struct Diagnostic {
  enum class Severity { Error, Warning, Note };
  Severity severity = Severity::Warning;
  SourceLoc loc;
  std::string message;
  std::string str() const;  // "file:line:col: warning: message"
};

struct ReadResult {
  Model model;
  std::vector<Diagnostic> warnings;  // valid but suspicious (docs/model-format.md, "Warnings")
};

// Throws InputError on the first error. `file` names the source in messages. A file larger than
// max_bytes (--max-input-bytes) is refused, a device or pipe as soon as it passes that.
ReadResult read_model_file(const std::string& path, std::uint64_t max_bytes = kDefaultMaxInputBytes);
ReadResult read_model_string(const std::string& yaml_text, const std::string& file = "<string>");

}  // namespace mrsc
