// Issue 12 end to end, the slow part (label slow: the release run only): a task of 40 000 states in a
// line through the commands that crashed on it, and --time-limit on a chain build that never ends.
#include "support/LargeModels.hpp"
#include "LongRunHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::Scratch;
using mrsc::test::seconds_since;

namespace {

namespace fs = std::filesystem;



const std::string kHuge = mrsc::test::huge_model();

}  // namespace

TEST_CASE("a 40 000-state task in a line goes through check, analyze and simulate (defect 1)", "[cli][scale]") {
  Scratch s("mrsc-scale");
  const std::string line = quote(s.file("line.yaml", mrsc::test::linear_task_yaml(40000)));
  CHECK(run_mrsc("check --no-chain " + line).code == 0);  // was SIGSEGV: -1
  auto a = run_mrsc("analyze --json " + line);
  REQUIRE(a.code == 0);
  CHECK(nlohmann::json::parse(a.out)["p_success"] == 1.0);
  CHECK(run_mrsc("simulate --trials 20 " + line).code == 0);
}

TEST_CASE("a time limit stops a chain build that never ends, in about the limit, with exit 3 (defect 8)", "[cli][time-limit]") {
  for (const char* cmd : {"analyze", "check", "export --prism /tmp/mrsc-never", "query", "curves --rounds 5"}) {
    INFO(cmd);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string property = std::string(cmd) == "query" ? " 'P=? [ F success ]'" : "";
    auto r = run_mrsc(std::string(cmd) + " " + kHuge + property + " --time-limit 2");
    CHECK(seconds_since(t0) < 8.0);
    CHECK(r.code == 3);
    CHECK_THAT(r.err, Catch::Contains("the time limit of 2 s (--time-limit) was reached while building the chain"));
    // The kernel polls inside the one huge first round: a cooperative stop, not the supervisor's.
    CHECK_THAT(r.err, Catch::Contains("(inside one round)"));
    CHECK(r.err.find("ended without one") == std::string::npos);
  }
}

TEST_CASE("the --max-states guard stops the one huge round of a million robots from inside it, at once (defect 8)", "[cli][max-states]") {
  // Task 1's round from S3 walks 1e6 robots whose internal states are counted: ~1e12 key updates
  // before its 1e6 + 1 successors exist. The guard counts the successors the walk's keys lead to.
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_mrsc("analyze " + kHuge + " --max-states 50 --time-limit 120");  // the limit: a backstop, not the test
  CHECK(seconds_since(t0) < 10.0);
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("the chain has more than --max-states 50 states: stopped after reaching 3 states (2 explored)"));
  CHECK_THAT(r.err, Catch::Contains("in a round from task state 'S3' that alone leads to more states than that "
                                    "(stopped inside the round after finding 51 distinct successors)"));
  CHECK(r.err.find("time limit") == std::string::npos);
}

