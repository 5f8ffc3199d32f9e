// `mrsc construction` as a user runs it: --show --json prints the sites, -o writes the model,
// bad input exits 2 naming file:line:column (docs/construction.md).
#include "TestLayouts.hpp"

#include "mrsc/construction/ModelFile.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

struct Run {
  int status = -1;
  std::string out;
};

// Runs mrsc with the arguments (shell words), stdout captured, stderr to `err` when given.
Run run_mrsc(const std::string& args, const std::string& err = "/dev/null") {
  const std::string cmd = std::string("'") + MRSC_BINARY + "' " + args + " 2>" + err;
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("mrsc-construction-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("mrsc construction --show --json prints every state's sites") {
  const Run r = run_mrsc("construction --show --json '" + example_path("task1.yaml") + "'");
  REQUIRE(r.status == 0);
  const Layout l = read_layout_file(example_path("task1.yaml"));
  // The documented shape, in layout order: {"states": {"S1": {"sites": ["<FLUSH B R>", "<FLUSH R B>"]}, ...}}
  CHECK_THAT(r.out, Catch::Contains("\"S1\": {\n      \"sites\": [\n        \"<FLUSH B R>\",\n        \"<FLUSH R B>\"\n      ]"));
  std::size_t at = 0;
  for (const auto& s : l.states) {
    const std::size_t p = r.out.find("\"" + s.name + "\": {", at);
    REQUIRE(p != std::string::npos);
    at = p;
    for (const auto& n : site_names(s.grid)) CHECK(r.out.find("\"" + n + "\"", p) != std::string::npos);
  }
}

TEST_CASE("mrsc construction --show prints grids and site positions") {
  const Run r = run_mrsc("construction --show '" + example_path("task1.yaml") + "'");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("S2\n") && Catch::Contains("3 sites:") &&
                        Catch::Contains("<CORNER G B>  in the nook at row 1, column 3, facing south-west"));
}

TEST_CASE("mrsc construction -o writes the model the library generates") {
  const auto out = scratch("task2-model.yaml");
  const Run r = run_mrsc("construction '" + example_path("task2.yaml") + "' -o '" + out.string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK(slurp(out.string()) == model_file(read_layout_file(example_path("task2.yaml")), {}, "task2.yaml").text);
  CHECK(run_mrsc("check '" + out.string() + "'").status == 0);
  const Run quiet = run_mrsc("construction '" + example_path("task2.yaml") + "' --no-noise --all-actions");
  REQUIRE(quiet.status == 0);
  CHECK_THAT(quiet.out, Catch::Contains("--all-actions --no-noise") && Catch::Contains("flush_success 1,"));
}

TEST_CASE("mrsc construction exits 2 on bad input, naming the place") {
  const auto bad = scratch("bad.yaml");
  {
    std::ofstream f(bad);
    f << "format: mrsc-construction/1\nstates:\n  A: |\n    R  X\nstart: A\nterminal: [A]\nedges: []\n";
  }
  const auto err = scratch("err.txt");
  CHECK(run_mrsc("construction '" + bad.string() + "'", err.string()).status == 2);
  CHECK_THAT(slurp(err.string()), Catch::Contains(bad.string() + ":4:8: error: state A: unknown cell 'X'"));
  CHECK(run_mrsc("construction /nonexistent/layout.yaml").status == 2);
  CHECK(run_mrsc("construction --json '" + example_path("task1.yaml") + "'").status == 2);  // --json needs --show
  CHECK(run_mrsc("construction '" + example_path("task1.yaml") + "' --controller /nonexistent.yaml").status == 2);
}
