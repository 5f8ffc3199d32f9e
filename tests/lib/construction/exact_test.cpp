// Task 1 with the noise off, solved exactly by `mrsc analyze --solver rational` (issue 6, part 4):
// Tables 5.2 and 5.3 always complete it; Table 5.1 almost never does.
#include "TestLayouts.hpp"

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

}  // namespace

TEST_CASE("With the noise off, the Table 5.2 controller completes Task 1 with probability exactly 1") {
  const std::string m = noiseless_model("dact-is-nocomm");
  for (int robots : {1, 2, 3}) {
    INFO(robots << " robots");
    CHECK(exact_success(m, robots) == "1");
  }
}

TEST_CASE("With the noise off, the Table 5.3 controller completes Task 1 with probability exactly 1") {
  const std::string m = noiseless_model("dact-nois-comm");
  for (int robots : {2, 3, 8}) {  // one robot is stuck: it cannot hear a message while it acts
    INFO(robots << " robots");
    CHECK(exact_success(m, robots) == "1");
  }
}

TEST_CASE("With the noise off, the Table 5.1 controller almost never completes Task 1") {
  const std::string m = noiseless_model("dact-nois-nocomm");
  // One robot, worked by hand: in each state it acts on a uniformly random site; the sites whose
  // rule is a wrong placement end the trial, those without a rule do nothing. The chance that the
  // right site comes first is 1/2 (S1), 1/3 (S2 to S6), 1/2 (S7 to S9) and 1 (S10).
  CHECK(exact_success(m, 1) == "1/3888");
  // Eight robots, as in the dissertation (the exact engine's value, about 3.8e-7).
  CHECK(exact_success(m, 8) == "349676537049374691811629721/920658503132831181314414727659520");
}
