// `mrsc analyze --dot/--svg` end to end: the files are written whole (and listed by --json as
// export lists its own), or not at all when the directory is missing, Graphviz is missing or the
// analysis cannot finish; each of those is exit 2 or 3 with a message that says why.
#include "LongRunHelpers.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::run_mrsc_with;
using mrsc::test::Scratch;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool graphviz_installed() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("analyze --dot writes the task DAG and --json lists the file", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto dot = s.dir / "task.dot";
  auto r = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --dot " + quote(dot.string()) + " --json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["files"].size() == 1);
  CHECK(j["files"][0]["path"] == dot.string());
  CHECK(j["files"][0]["kind"] == "dot");
  CHECK(j["files"][0]["bytes"] == std::filesystem::file_size(dot));
  CHECK(j.contains("explain") == false);  // the picture does not add --explain's output
  const std::string text = slurp(dot);
  CHECK(text.rfind("digraph task {", 0) == 0);
  CHECK_THAT(text, Catch::Contains("s0 -> s1 [label=\"0.5\""));
  CHECK(s.entries() == 1);  // no temporary file left beside it

  auto plain = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --dot " + quote(dot.string()));
  CHECK(plain.code == 0);
  CHECK_THAT(plain.out, Catch::Contains("wrote " + dot.string() + " (the task DAG: 3 states, 2 edges)"));
}

TEST_CASE("analyze --dot into a directory that does not exist is exit 2 and writes nothing", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto dot = s.dir / "missing" / "task.dot";
  auto r = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --dot " + quote(dot.string()));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("task.dot"));
  CHECK(r.out.empty());  // it stops before the analysis
  CHECK_FALSE(std::filesystem::exists(dot));
  CHECK(s.entries() == 0);
}

TEST_CASE("analyze --dot with an analysis that cannot finish leaves no file", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto dot = s.dir / "task.dot";
  auto r = run_mrsc("analyze " + example("aliasing/internal-state.yaml") + " --robots 3 --max-states 2 --dot " + quote(dot.string()));
  CHECK(r.code == 3);
  CHECK(s.entries() == 0);
}

TEST_CASE("analyze --svg without Graphviz on PATH is exit 2 naming the package, and writes nothing", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto empty = s.dir / "bin";
  std::filesystem::create_directories(empty);
  const auto svg = s.dir / "task.svg", dot = s.dir / "task.dot";
  auto r = run_mrsc_with("PATH=" + quote(empty.string()),
                         "analyze " + example("aliasing/stateless.yaml") + " --dot " + quote(dot.string()) + " --svg " + quote(svg.string()));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("graphviz") && Catch::Contains("--svg"));
  CHECK_FALSE(std::filesystem::exists(svg));
  CHECK_FALSE(std::filesystem::exists(dot));  // neither file: the check comes first

  auto j = run_mrsc_with("PATH=" + quote(empty.string()), "analyze " + example("aliasing/stateless.yaml") + " --svg " + quote(svg.string()) + " --json");
  CHECK(j.code == 2);
  CHECK(nlohmann::json::parse(j.out)["error"]["code"] == 2);
}

TEST_CASE("analyze --svg with Graphviz writes the drawing", "[cli][picture]") {
  if (!graphviz_installed()) {
    WARN("Graphviz's dot is not installed: --svg is not drawn here");
    return;
  }
  Scratch s("mrsc-picture");
  const auto svg = s.dir / "task.svg";
  auto r = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --svg " + quote(svg.string()) + " --json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["files"].size() == 1);
  CHECK(j["files"][0]["kind"] == "svg");
  const std::string text = slurp(svg);
  CHECK(j["files"][0]["bytes"] == text.size());
  CHECK_THAT(text, Catch::Contains("<svg") && Catch::Contains("S0") && Catch::Contains("reached 0.5"));
}

TEST_CASE("analyze --dot and --svg naming the same file is exit 2", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto f = quote((s.dir / "x").string());
  auto r = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --dot " + f + " --svg " + f);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("same file"));
  CHECK(s.entries() == 0);
}
