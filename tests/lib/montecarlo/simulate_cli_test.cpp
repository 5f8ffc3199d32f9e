// `mrsc simulate` end to end: the built binary on examples/aliasing, its JSON, thread-invariant
// output, the paper rule's label, and exit code 2 with a clear message for every malformed option.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path in single quotes for the shell (built with += : `"'" + std::string` trips GCC 12's -Wrestrict).
std::string quoted(const std::string& path) {
  std::string s = "'";
  s += path;
  s += "'";
  return s;
}

// Runs `mrsc simulate ARGS` with stdout and stderr captured in files.
Run simulate(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-simulate-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / ("out" + std::to_string(counter));
  const auto err = dir / ("err" + std::to_string(counter++));
  const std::string command = quoted(MRSC_BINARY) + " simulate " + args + " >" + quoted(out.string()) + " 2>" + quoted(err.string());
  const int status = std::system(command.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string example(const char* name) { return quoted(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/" + name); }

}  // namespace

TEST_CASE("simulate --json prints one object whose intervals contain the hand-computed values", "[cli][simulate]") {
  struct Case {
    const char* file;
    int robots;
    double p;
  };
  for (const Case& c : {Case{"stateless.yaml", 2, 0.25}, Case{"internal-state.yaml", 3, 3.0 / 7},
                        Case{"communication.yaml", 2, 2.0 / 3}}) {
    INFO(c.file << " with " << c.robots << " robots");
    const Run r = simulate(example(c.file) + " --robots " + std::to_string(c.robots) +
                           " --trials 20000 --confidence 0.999 --json --quiet");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);  // throws unless stdout is exactly one JSON value
    REQUIRE(j.is_object());
    CHECK(j["robots"] == c.robots);
    CHECK(j["trials"] == 20000);
    CHECK(j["seed"] == 1);
    CHECK(j["successes"].get<long>() + j["failures"].get<long>() + j["timeouts"].get<long>() == 20000);
    CHECK(j["p_success"]["method"] == "wilson");
    CHECK(j["p_success"]["confidence"] == 0.999);
    CHECK(j["p_success"]["low"].get<double>() <= c.p);
    CHECK(c.p <= j["p_success"]["high"].get<double>());
    CHECK(j["p_failure"]["low"].get<double>() <= 1 - c.p);
    CHECK(j["reach"]["S0"] == 1.0);
    CHECK(j["reach"]["S2"] == j["p_success"]["estimate"]);
    CHECK(j["terminal"]["S2"] == j["p_success"]["estimate"]);
    CHECK(j["mean_rounds"].is_number());
    CHECK(j["mean_rounds_interval"]["method"].is_string());
    CHECK(j["stop"]["rule"] == "trials");
    CHECK(j["warnings"].is_array());
  }
}

TEST_CASE("simulate output is the same for any --threads with the same --seed", "[cli][simulate]") {
  const std::string args = example("internal-state.yaml") + " --robots 3 --trials 30000 --seed 9 --max-rounds 6 --quiet";
  const Run one = simulate(args + " --threads 1");
  const Run three = simulate(args + " --threads 3");
  REQUIRE(one.code == 0);
  REQUIRE(three.code == 0);
  auto without_threads = [](std::string text) {
    const auto at = text.find("threads");
    return text.erase(at, text.find('\n', at) - at);
  };
  CHECK(without_threads(one.out) == without_threads(three.out));
  const Run json1 = simulate(args + " --threads 1 --json");
  const Run json3 = simulate(args + " --threads 3 --json");
  auto a = nlohmann::json::parse(json1.out), b = nlohmann::json::parse(json3.out);
  a.erase("threads");
  b.erase("threads");
  CHECK(a == b);
  CHECK(a["timeouts"].get<long>() > 0);
}

TEST_CASE("simulate prints an aligned table with the three outcomes and every task state", "[cli][simulate]") {
  const Run r = simulate(example("stateless.yaml") + " --robots 1 --trials 2000 --quiet --interval clopper-pearson");
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  for (const char* text : {"  success ", "  failure ", "  timeout ", "95% interval (clopper-pearson)", "mean rounds to end",
                           "  S0 ", "  S1 ", "  S2 "})
    CHECK_THAT(r.out, Catch::Contains(text));
}

TEST_CASE("simulate --precision runs the Hoeffding trial count; --stop paper says it has no guarantee", "[cli][simulate]") {
  const Run h = simulate(example("stateless.yaml") + " --precision 0.01 --json --quiet");
  REQUIRE(h.code == 0);
  const auto j = nlohmann::json::parse(h.out);
  CHECK(j["trials"] == 18445);
  CHECK(j["stop"]["rule"] == "hoeffding");
  CHECK(j["stop"]["guarantee"] == true);
  const Run p = simulate(example("stateless.yaml") + " --precision 0.001 --stop paper --json --quiet");
  REQUIRE(p.code == 0);
  const auto k = nlohmann::json::parse(p.out);
  CHECK(k["stop"]["rule"] == "paper");
  CHECK(k["stop"]["guarantee"] == false);
  CHECK(k["trials"].get<long>() % 1000 == 0);
  const Run human = simulate(example("stateless.yaml") + " --precision 0.001 --stop paper --quiet");
  CHECK_THAT(human.out, Catch::Contains("NO coverage guarantee"));
  const Run help = simulate("--help");
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("NO coverage guarantee"));
}

TEST_CASE("simulate with a stuck model reports every trial as a timeout", "[cli][simulate]") {
  const Run r = simulate(example("communication.yaml") + " --robots 1 --trials 5000 --json --quiet");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["timeouts"] == 5000);
  CHECK(j["mean_rounds"].is_null());
  CHECK(j["p_success"]["estimate"] == 0.0);
}

TEST_CASE("malformed simulate arguments exit with code 2 and say what is wrong", "[cli][simulate]") {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"--trials 0", "--trials"},
      {"--trials -3", "--trials"},
      {"--trials 12x", "--trials"},
      {"--trials 10 --precision 0.1", "cannot be combined"},
      {"--precision 0", "--precision"},
      {"--precision 1.5", "--precision"},
      {"--precision 1e-9", "10^12"},
      {"--stop paper", "--stop needs --precision"},
      {"--precision 0.1 --stop sometimes", "--stop"},
      {"--confidence 1", "--confidence"},
      {"--confidence -0.5", "--confidence"},
      {"--confidence 95", "--confidence"},
      {"--confidence nan", "--confidence"},
      {"--interval wald", "--interval"},
      {"--seed -1", "--seed"},
      {"--seed 99999999999999999999999", "--seed"},
      {"--threads 0", "--threads"},
      {"--threads two", "--threads"},
      {"--robots 0", "--robots"},
      {"--max-rounds 0", "--max-rounds"},
      {"--max-rounds 1e10", "--max-rounds"},
      {"--no-such-option", "no-such-option"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run r = simulate(example("stateless.yaml") + " " + c.args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK(r.out.empty());
  }
  const Run missing = simulate(quoted(std::string(MRSC_SOURCE_DIR) + "/examples/no-such-model.yaml"));
  CHECK(missing.code == 2);
  CHECK_FALSE(missing.err.empty());
}

TEST_CASE("simulate refuses a model without a controller with exit code 2", "[cli][simulate]") {
  const auto path = std::filesystem::temp_directory_path() / ("mrsc-no-controller-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << R"yaml(format: mrsc/1
robots: 1
world:
  unlisted: fail
  states:
    S0:
      observe: {"<x>": 1}
      act:
        "<a>": {S1: 1}
task:
  start: S0
  terminal: [S1]
  edges: [[S0, S1]]
)yaml";
  const Run r = simulate(quoted(path.string()) + " --trials 10");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("no controller"));
  std::filesystem::remove(path);
}
