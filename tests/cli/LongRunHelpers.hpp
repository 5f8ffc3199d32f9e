// What the tests of tests/cli share: a scratch directory removed with the test, elapsed seconds, and
// the model whose first round never ends in practice (Task 1 with a million robots).
#pragma once

#include "support/RunMrsc.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace mrsc::test {

// A scratch directory for the files a test writes, removed with it.
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& prefix = "mrsc-cli")
      : dir(std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
  }
};

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One round of this takes hours: only a time limit or a signal ends it.
inline std::string huge_model() { return example("construction/task1-dact-is-nocomm.yaml") + " --robots 1000000"; }

}  // namespace mrsc::test
