// `mrsc synth` with every method and the gradient optimizer on every example model file: the aliasing and
// design-check examples, the tracker, and every model of examples/construction (3 robots). Label slow.
// Smoke tests (see CliRun.hpp): exit codes and two words; the real checks are listed there.
#include "synth/CliRun.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mrsc::test;

TEST_CASE("smoke: mrsc synth runs every method on the aliasing and design-check examples", "[cli][synth][smoke]") {
  for (const char* f : {"aliasing/stateless.yaml", "aliasing/internal-state.yaml", "aliasing/communication.yaml", "checks/interference.yaml",
                        "checks/leaky-guard.yaml", "checks/missing-rule.yaml", "checks/never-fires.yaml", "checks/unobservable.yaml"})
    every_method(example(f), "");
  every_method(example("tracker/tracker8.yaml"), "--robots 4");  // 32 robots in the file: the benchmark's size
}

TEST_CASE("smoke: mrsc synth runs every method on the construction worlds", "[cli][synth][construction][smoke]") {
  for (const char* f : {"construction/task1-world.yaml", "construction/task2-world.yaml"}) every_method(example(f), "--robots 2");
}

TEST_CASE("smoke: mrsc synth runs every method on every construction example file", "[cli][synth][construction][slow][smoke]") {
  // The model files (format mrsc/1), not the layouts (mrsc-construction/1) beside them.
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(MRSC_SOURCE_DIR) + "/examples/construction")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("\nformat: mrsc/1\n") == std::string::npos) continue;
    every_method(quote(entry.path().string()), "--robots 3");
    ++models;
  }
  CHECK(models == 10);
}

