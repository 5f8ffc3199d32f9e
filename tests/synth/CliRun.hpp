// The synthesis CLI tests' shared steps (the binary run by tests/support/RunMrsc): every method on
// one file with the written model checked by `mrsc check` (tests/synth/cli*_test.cpp).
// every_method is a smoke test: it looks at exit codes and two words of the report, and the test
// cases that use it are named "smoke: ..." and tagged [smoke]. The behaviours it touches are
// checked for real elsewhere: what each method synthesizes in tests/synth/{baseline,
// internal_state,communication,genetic,gradient}_test.cpp; the written file holding that
// controller, and synth's findings being check's findings, in tests/synth/cli_test.cpp
// ("the model synth writes is the controller it reports ...").
#pragma once

#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace mrsc::test {

// The binary's stdout and exit code (tests/support/RunMrsc; stderr is kept apart).
using Run = CliRun;

inline std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mrsc-synth-test-" + std::to_string(getpid()) + "-" + name)).string();
}

inline const std::vector<std::string> kMethods = {"--method dact-nois-nocomm", "--method dact-is-nocomm", "--method dact-nois-comm",
                                           "--method pact-nois-nocomm", "--method pact-nois-nocomm --optimizer gradient"};

// Smoke: runs every method on the file; each writes a model that `mrsc check` reads (exit 0 or 1, never 2).
inline void every_method(const std::string& file, const std::string& extra) {
  for (const auto& m : kMethods) {
    INFO(file << " " << m);
    const std::string out = temp_file("out.yaml");
    const Run r = run_mrsc("synth " + file + " " + m + " " + extra + " -o " + out);
    CHECK((r.code == 0 || r.code == 1));
    CHECK(r.out.find("Decisions") != std::string::npos);
    CHECK(r.out.find("P(success)") != std::string::npos);
    const Run c = run_mrsc("check " + out + " " + extra);
    CHECK((c.code == 0 || c.code == 1));
    CHECK(c.code == r.code);  // synth's findings are check's findings
    std::filesystem::remove(out);
  }
}


}  // namespace mrsc::test
