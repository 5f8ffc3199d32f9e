// Runs the built `mrsc` binary from a test, as a user would: arguments through the shell, stdout,
// stderr and the exit code captured separately. Paths are quoted with quote().
#pragma once

#include <filesystem>
#include <string>

namespace mrsc::test {

struct CliRun {
  int code = -1;    // the exit code; -1 if the program did not exit normally (a crash)
  std::string out;  // stdout
  std::string err;  // stderr
};

// `mrsc ARGS` (ARGS is shell text; quote paths with quote()).
CliRun run_mrsc(const std::string& args);

// `ENV mrsc ARGS`: ENV is shell variable assignments for mrsc alone ("PATH=/nowhere"), quoted as needed.
CliRun run_mrsc_with(const std::string& env, const std::string& args);

// `mrsc ARGS` sent SIGINT after `seconds` (then again after another `seconds` when `signals` is 2),
// as a user pressing Ctrl-C; the exit code is the program's own (130), or 128 + signal if it died.
CliRun run_mrsc_interrupted(const std::string& args, double seconds, int signals = 1);
// `mrsc ARGS` sent `count` SIGINTs back to back after `seconds`: one stop request delivered several
// times, as GNU timeout and process-group signals do.
CliRun run_mrsc_interrupted_burst(const std::string& args, double seconds, int count);
// SIGINT after `seconds`, then again every `every` seconds until the process has ended (at most
// `most` signals). A background job of a script starts with SIGINT ignored until mrsc installs its
// handler, so on a slow start (a sanitizer build, a loaded machine) a first signal can be lost; this
// makes sure the run receives the signals its test needs.
CliRun run_mrsc_signalled_until_exit(const std::string& args, double seconds, double every, int most = 20);

// `mrsc ARGS` under a virtual-memory limit of `kib` KiB (ulimit -v), as on a machine with little memory.
CliRun run_mrsc_limited(const std::string& args, long kib);

// `LAUNCHER mrsc ARGS`, e.g. LAUNCHER = "mpirun -np 2": shell text in front of the binary. The words
// MRSC, OUT and ERR must not appear in it (run_mrsc's placeholders); `MRSC` in ARGS is the binary again
// (for mpirun's "A : B" form).
CliRun run_mrsc_launched(const std::string& launcher, const std::string& args);

// The bytes of a file ("" when it cannot be read): what a run wrote, to compare.
std::string slurp(const std::filesystem::path& path);

// A single-quoted shell word.
std::string quote(const std::string& text);

// The absolute path of a file in the source tree, quoted: example("aliasing/stateless.yaml").
std::string example(const std::string& relative);

}  // namespace mrsc::test
