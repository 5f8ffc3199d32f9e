// Where a model element was written (file, 1-based line and column), for error messages.
// Elements built in code rather than read from a file have line 0.
#pragma once

#include <string>

namespace mrsc {

struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return line > 0; }
  std::string str() const {
    if (!known()) return file.empty() ? std::string("<model>") : file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

}  // namespace mrsc
