// Task 1 with the noise off, solved exactly by `mrsc analyze --solver rational` (issue 6, part 4):
// Tables 5.2 and 5.3 always complete it; Table 5.1 almost never does. Every expected value comes
// from outside the exact engine (issue 12): a derivation by hand written beside it, or the
// brute-force evaluator of docs/semantics.md (tests/support/BruteForce.hpp), which enumerates every
// robot's draws and every order over the full tuple (m_1..m_N) and shares no code with the engine's
// chain or solver.
#include "TestLayouts.hpp"

#include "mrsc/parse/ModelReader.hpp"
#include "support/BruteForce.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

using namespace mrsc::construction::test;

namespace {

std::string run_ok(const std::string& args) {
  const std::string cmd = std::string("'") + MRSC_BINARY + "' " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int st = pclose(p);
  INFO(cmd);
  REQUIRE(WIFEXITED(st));
  REQUIRE(WEXITSTATUS(st) == 0);
  return out;
}

// The noise-off model of Task 1 with one of the transcribed controllers.
std::string noiseless_model(const std::string& controller) {
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-construction-exact-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / ("task1-" + controller + ".yaml")).string();
  run_ok("construction --no-noise '" + example_path("task1.yaml") + "' --controller '" +
         example_path("controllers/task1-" + controller + ".yaml") + "' -o '" + out + "'");
  return out;
}

// P(success) as the exact rational's text.
std::string exact_success(const std::string& model, int robots) {
  const auto j = nlohmann::json::parse(
      run_ok("analyze '" + model + "' --solver rational --json --robots " + std::to_string(robots)));
  return j.at("p_success_exact").get<std::string>();
}

// P(success) of the same model file by the brute force, as the rational's text.
std::string brute_success(const std::string& model, int robots) {
  mrsc::Model m = mrsc::read_model_file(model).model;
  m.robots = robots;
  mrsc::test::BruteForceOptions o;
  o.max_branches = 20000000;
  return mrsc::test::brute_force(m, o).success.get_str();
}

}  // namespace

TEST_CASE("With the noise off, the Table 5.2 controller completes Task 1 with probability exactly 1") {
  const std::string m = noiseless_model("dact-is-nocomm");
  // 1 is the dissertation's claim (Section 5.1.3.1: with no noise Table 5.2 always completes the
  // task), not a number the engine printed; the brute force confirms it on its own at N = 2.
  for (int robots : {1, 2, 3}) {
    INFO(robots << " robots");
    CHECK(exact_success(m, robots) == "1");
  }
  CHECK(brute_success(m, 2) == "1");
}

TEST_CASE("With the noise off, the Table 5.3 controller completes Task 1 with probability exactly 1") {
  const std::string m = noiseless_model("dact-nois-comm");
  for (int robots : {2, 3, 8}) {  // one robot is stuck: it cannot hear a message while it acts
    INFO(robots << " robots");
    CHECK(exact_success(m, robots) == "1");
  }
  CHECK(brute_success(m, 2) == "1");
}

TEST_CASE("With the noise off, the Table 5.1 controller almost never completes Task 1") {
  const std::string m = noiseless_model("dact-nois-nocomm");
  // One robot, worked by hand: in each state it acts on a uniformly random site; the sites whose
  // rule is a wrong placement end the trial, those without a rule do nothing. The chance that the
  // right site comes first is 1/2 (S1), 1/3 (S2 to S6), 1/2 (S7 to S9) and 1 (S10).
  // The product: 1/2 * (1/3)^5 * (1/2)^3 * 1 = 1/(2 * 243 * 8) = 1/3888.
  CHECK(exact_success(m, 1) == "1/3888");
  CHECK(brute_success(m, 1) == "1/3888");
  // Two and three robots: the brute force's value, which the exact engine must reproduce digit for
  // digit. (Eight robots, the dissertation's number, are beyond the brute force; the value the
  // engine printed for them is no independent check and is not pinned here.)
  for (int robots : {2, 3}) {
    INFO(robots << " robots");
    CHECK(exact_success(m, robots) == brute_success(m, robots));
  }
}
