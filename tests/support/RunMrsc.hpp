// Runs the built `mrsc` binary from a test, as a user would: arguments through the shell, stdout,
// stderr and the exit code captured separately. Paths are quoted with quote().
#pragma once

#include <string>

namespace mrsc::test {

struct CliRun {
  int code = -1;    // the exit code; -1 if the program did not exit normally (a crash)
  std::string out;  // stdout
  std::string err;  // stderr
};

// `mrsc ARGS` (ARGS is shell text; quote paths with quote()).
CliRun run_mrsc(const std::string& args);

// A single-quoted shell word.
std::string quote(const std::string& text);

// The absolute path of a file in the source tree, quoted: example("aliasing/stateless.yaml").
std::string example(const std::string& relative);

}  // namespace mrsc::test
