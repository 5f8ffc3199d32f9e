// Running the mrsc binary from the synthesis CLI tests: the output, the exit code, and every method on
// one file with the written model checked by `mrsc check` (tests/synth/cli*_test.cpp).
#pragma once

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace mrsc::test {


struct Run {
  int code = -1;
  std::string out;
};

inline Run run_mrsc(const std::string& args) {
  const std::string cmd = std::string(MRSC_BINARY) + " " + args + " 2>/dev/null";
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string example(const std::string& rel) { return std::string(MRSC_SOURCE_DIR) + "/examples/" + rel; }

inline std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mrsc-synth-test-" + std::to_string(getpid()) + "-" + name)).string();
}

inline const std::vector<std::string> kMethods = {"--method dact-nois-nocomm", "--method dact-is-nocomm", "--method dact-nois-comm",
                                           "--method pact-nois-nocomm", "--method pact-nois-nocomm --optimizer gradient"};

// Runs every method on the file; each writes a model that `mrsc check` reads (exit 0 or 1, never 2).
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
