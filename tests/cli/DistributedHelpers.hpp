// Shared by the tests of split runs (--shard and merge, mpirun): outputs compared with the one field
// that may differ between splits, the worker-thread count, left out (scratch directories: LongRunHelpers.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

namespace mrsc::test {

// The text output without its "threads" row.
inline std::string without_threads_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("  threads ", 0) != 0) out += line + "\n";
  return out;
}

// The --json output without its "threads" member, as text (every number as printed).
inline std::string without_threads_json(const std::string& text) {
  auto j = nlohmann::ordered_json::parse(text);
  j.erase("threads");
  return j.dump(2);
}

}  // namespace mrsc::test
