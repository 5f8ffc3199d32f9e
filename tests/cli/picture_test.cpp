// `mrsc analyze --dot/--svg` and `mrsc construction --show --svg` end to end: the files are written
// whole (and listed by --json as export lists its own), or not at all when the directory is missing,
// Graphviz is missing or the analysis cannot finish; each of those is exit 2 or 3 with a message that
// says why.
#include "LongRunHelpers.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::run_mrsc_with;
using mrsc::test::Scratch;
using mrsc::test::slurp;

namespace {

bool graphviz_installed() { return std::system("command -v dot >/dev/null 2>&1") == 0; }
bool python_installed() { return std::system("command -v python3 >/dev/null 2>&1") == 0; }

// An SVG file parsed by a real XML parser (python3's xml.etree, which rejects what is not
// well-formed): "panels P bricks B sites S", or the parser's complaint.
std::string parsed_svg(const std::filesystem::path& file) {
  const std::string script =
      "import sys, xml.etree.ElementTree as E\n"
      "root = E.parse(sys.argv[1]).getroot()\n"
      "ns = '{http://www.w3.org/2000/svg}'\n"
      "assert root.tag == ns + 'svg', root.tag\n"
      "count = lambda tag, cls: sum(1 for e in root.iter(ns + tag) if e.get('class') == cls)\n"
      "print('panels', count('g', 'state'), 'bricks', count('rect', 'brick'), 'sites', count('g', 'site'))\n";
  const std::string cmd = "python3 -c " + quote(script) + " " + quote(file.string()) + " 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "popen failed";
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  pclose(p);
  return out;
}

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

TEST_CASE("construction --show --svg writes one well-formed SVG with a panel per state", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto svg = s.dir / "task1.svg";
  auto r = run_mrsc("construction " + example("construction/task1.yaml") + " --show --svg " + quote(svg.string()));
  REQUIRE(r.code == 0);
  // The text view as without --svg, then what was written.
  auto plain = run_mrsc("construction " + example("construction/task1.yaml") + " --show");
  REQUIRE(plain.code == 0);
  CHECK(r.out == plain.out + "\nwrote " + svg.string() + " (the grids and sites of 11 states)\n");
  CHECK(s.entries() == 1);  // no temporary file left beside it
  const std::string text = slurp(svg);
  CHECK(text.rfind("<?xml", 0) == 0);
  CHECK_THAT(text, Catch::Contains("Construction Task 1: 11 states, 10 edges") && Catch::Contains("&lt;CORNER G B&gt;"));
  if (python_installed()) {
    // Task 1: S1 has 2 bricks and each of the ten steps adds one (2 + 3 + ... + 12 = 77); the sites
    // are those of docs/construction.md's table (2 + 3 + 4 + 5 + 6 + 7 + 8 + 8 + 8 + 9 + 10 = 70).
    CHECK(parsed_svg(svg) == "panels 11 bricks 77 sites 70\n");
  } else {
    WARN("python3 is not installed: the SVG is not parsed by an independent XML parser here");
  }

  auto j = run_mrsc("construction " + example("construction/task1.yaml") + " --show --json --svg " + quote(svg.string()));
  REQUIRE(j.code == 0);
  const auto json = nlohmann::json::parse(j.out);
  CHECK(json["states"].size() == 11);
  REQUIRE(json["files"].size() == 1);
  CHECK(json["files"][0]["path"] == svg.string());
  CHECK(json["files"][0]["kind"] == "svg");
  CHECK(json["files"][0]["bytes"] == std::filesystem::file_size(svg));
  CHECK(slurp(svg) == text);  // the same picture, rewritten
}

TEST_CASE("construction --svg without --show, or with an empty name, is exit 2 and writes nothing", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const auto svg = s.dir / "x.svg";
  auto r = run_mrsc("construction " + example("construction/task1.yaml") + " --svg " + quote(svg.string()));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--svg requires --show"));
  CHECK(r.out.empty());
  auto empty = run_mrsc("construction " + example("construction/task1.yaml") + " --show --svg ''");
  CHECK(empty.code == 2);
  CHECK_THAT(empty.err, Catch::Contains("--svg: needs a file name"));
  CHECK(s.entries() == 0);
}

TEST_CASE("construction --show --svg into a directory that does not exist is exit 2 and writes nothing", "[cli][picture]") {
  auto r = run_mrsc("construction " + example("construction/task1.yaml") + " --show --svg /nonexistent/dir/x.svg");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("/nonexistent/dir/x.svg: error: cannot create a file in /nonexistent/dir"));
  CHECK(r.out.empty());  // nothing printed: the picture comes first
  CHECK_FALSE(std::filesystem::exists("/nonexistent/dir/x.svg"));
  auto j = run_mrsc("construction " + example("construction/task1.yaml") + " --show --json --svg /nonexistent/dir/x.svg");
  CHECK(j.code == 2);
  CHECK(nlohmann::json::parse(j.out)["error"]["code"] == 2);

  Scratch s("mrsc-picture");
  auto missing = run_mrsc("construction " + example("construction/task1.yaml") + " --show --svg " + quote((s.dir / "missing" / "x.svg").string()));
  CHECK(missing.code == 2);
  CHECK(s.entries() == 0);
}

TEST_CASE("construction --show --svg with a bad layout leaves an existing file untouched", "[cli][picture]") {
  Scratch s("mrsc-picture");
  const std::string svg = s.file("old.svg", "old");
  const std::string bad = s.file("bad.yaml", "format: mrsc-construction/1\nstates:\n  A: |\n    R  X\nstart: A\nterminal: [A]\nedges: []\n");
  auto r = run_mrsc("construction " + quote(bad) + " --show --svg " + quote(svg));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown cell 'X'"));
  CHECK(slurp(svg) == "old");
  CHECK(s.entries() == 2);
}
