// What the facade's tests share (facade_test.cpp, sweep_test.cpp): a file of the source tree by its
// relative path, and a whole file as text.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace mrsc::test {

inline std::string source(const std::string& relative) { return std::string(MRSC_SOURCE_DIR) + "/" + relative; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mrsc::test
