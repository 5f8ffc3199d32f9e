// Smoke tests (tag [smoke], names "smoke: ..."): every model file in examples/ goes through check,
// analyze and simulate without a crash, with plausible exit codes and outputs (the probabilities
// sum to 1; the estimate is near the exact value). They are not where these behaviours are
// checked; the real checks, with values derived independently, are elsewhere:
//   - check's findings and exit codes: tests/verifier/checks/cli_test.cpp (the aliasing and
//     checks/ examples, finding by finding) and controller_checks_test.cpp; foraging's
//     dact-nois-comm never completing: tests/verifier/analysis/foraging_test.cpp;
//   - analyze's numbers: tests/verifier/analysis/brute_force_agreement_test.cpp (against the brute
//     force) and hand_values_test.cpp; analyze --json's fields: tests/cli/cli_test.cpp;
//   - simulate's estimates: tests/lib/montecarlo/brute_force_agreement_test.cpp, and simulate
//     --json against a hand value: tests/cli/cli_test.cpp.
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using mrsc::test::quote;
using mrsc::test::run_mrsc;

namespace {

// The example files that are mrsc/1 models (layouts and controller fragments are not).
std::vector<std::filesystem::path> model_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(MRSC_SOURCE_DIR) + "/examples")) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("format:", 0) == 0) {
        if (line.find("mrsc/1") != std::string::npos && line.find("construction") == std::string::npos) out.push_back(e.path());
        break;
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool has_controller(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("controller:", 0) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE("smoke: there are example models to run", "[cli][examples][smoke]") { CHECK(model_files().size() >= 15); }

TEST_CASE("smoke: mrsc check accepts every example model (exit 0, or 1 for the deliberate design errors)", "[cli][examples][smoke]") {
  for (const auto& f : model_files()) {
    INFO(f.string());
    auto r = run_mrsc("check " + quote(f.string()) + " --json");
    CHECK((r.code == 0 || r.code == 1));
    auto j = nlohmann::json::parse(r.out);
    CHECK(j.contains("findings"));
    // Deliberate design errors: examples/checks, and the stateless communicating foraging controller
    // of Section 5.2.3.3, which the text says does not complete the task (exactly: it never can).
    if (r.code == 1)
      CHECK((f.string().find("/examples/checks/") != std::string::npos || f.string().find("/examples/foraging/dact-nois-comm.yaml") != std::string::npos));
  }
}

TEST_CASE("smoke: mrsc analyze and simulate run on every example with a controller, and agree", "[cli][examples][smoke]") {
  for (const auto& f : model_files()) {
    if (!has_controller(f)) continue;
    INFO(f.string());
    auto a = run_mrsc("analyze " + quote(f.string()) + " --json");
    REQUIRE(a.code == 0);
    auto ja = nlohmann::json::parse(a.out);
    double total = ja["p_success"].get<double>() + ja["p_failure"].get<double>() + ja["p_stuck"].get<double>();
    CHECK(total == Approx(1.0).margin(1e-9));
    CHECK(ja["residual"].get<double>() <= 1e-9);
    auto s = run_mrsc("simulate " + quote(f.string()) + " --trials 3000 --max-rounds 2000 --seed 7 --quiet --json");
    REQUIRE(s.code == 0);
    auto js = nlohmann::json::parse(s.out);
    // A 99.99% Wilson interval for 3000 trials is about +-0.035: the estimate must be that close
    // to the exact value unless the trials were cut (timeouts).
    if (js["timeouts"].get<int>() == 0) CHECK(js["p_success"]["estimate"].get<double>() == Approx(ja["p_success"].get<double>()).margin(0.04));
  }
}
