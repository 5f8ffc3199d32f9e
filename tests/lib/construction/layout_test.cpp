// Reading layouts (docs/construction.md, "Layout format"): what is accepted, and that every kind of
// bad input is an InputError naming file:line:column, never a crash.
#include "TestLayouts.hpp"

#include "construction/Layout.hpp"
#include "construction/ModelBuilder.hpp"
#include "model/Errors.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>

using namespace mrsc;
using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

mpq_class q(long n, long d) {
  mpq_class v(n, d);
  v.canonicalize();
  return v;
}

// Line numbers are used by the error tests below: keep them.
const std::string kTiny =
    "format: mrsc-construction/1\n"      // 1
    "name: tiny\n"                       // 2
    "robots: 2\n"                        // 3
    "states:\n"                          // 4
    "  A: |\n"                           // 5
    "    .  .  .\n"                      // 6
    "    .  R  B\n"                      // 7
    "  B: |\n"                           // 8
    "    .  G  .\n"                      // 9
    "    .  R  B\n"                      // 10
    "start: A\n"                         // 11
    "terminal: [B]\n"                    // 12
    "edges:\n"                           // 13
    "  - [A, B, \"<G RIGHT FLUSH R B>\"]\n";  // 14

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) out += (i == line ? with : l) + "\n";
  return out;
}

// The message of the InputError reading `text` throws ("" when it reads).
std::string error_of(const std::string& text) {
  try {
    read_layout_string(text, "tiny.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A small layout reads with its fields, and defaults fill the rest") {
  const Layout l = read_layout_string(kTiny, "tiny.yaml");
  CHECK(l.name == "tiny");
  CHECK(l.robots == 2);
  REQUIRE(l.states.size() == 2);
  CHECK(l.states[0].grid.rows() == 2);
  CHECK(l.states[0].grid.cols() == 3);
  CHECK(l.states[1].grid.at({0, 1}) == Colour::G);
  CHECK(l.states[0].loc.line == 5);
  CHECK(l.start == 0);
  CHECK(l.terminals == std::vector<int>{1});
  REQUIRE(l.edges.size() == 1);
  CHECK(l.edges[0].action.name() == "<G RIGHT FLUSH R B>");
  CHECK(l.edges[0].action_loc.line == 14);
  CHECK(l.noise.perceive == 1);
  CHECK(l.noise.flush_as_corner == q(115, 1000));
  CHECK(l.noise.corner_as_flush == q(1, 100));
  CHECK(l.noise.flush_success == q(985, 1000));
  CHECK(l.noise.corner_success == q(78, 100));
  CHECK(l.noise.misread == MisreadPolicy::Fail);
}

TEST_CASE("The noise can be switched off, given in part, or given as fractions") {
  SECTION("noise: off keeps perceive and clears the rest") {
    const Layout l = read_layout_string(kTiny + "noise: off\n", "tiny.yaml");
    CHECK(l.noise.is_off());
    CHECK(l.noise.perceive == 1);
  }
  SECTION("enabled: false with perceive") {
    const Layout l = read_layout_string(kTiny + "noise: {enabled: false, perceive: 1/3, misread: stay}\n", "tiny.yaml");
    CHECK(l.noise.is_off());
    CHECK(l.noise.perceive == q(1, 3));
    CHECK(l.noise.misread == MisreadPolicy::Stay);
  }
  SECTION("single values, exactly") {
    const Layout l = read_layout_string(kTiny + "noise: {corner_success: 0.5, flush_as_corner: 1/7}\n", "tiny.yaml");
    CHECK(l.noise.corner_success == q(1, 2));
    CHECK(l.noise.flush_as_corner == q(1, 7));
    CHECK(l.noise.flush_success == q(197, 200));
  }
}

TEST_CASE("Grid errors name the line and column of the bad cell or row") {
  CHECK_THAT(error_of(replace_line(kTiny, 7, "    .  R  Q")),
             Catch::Contains("tiny.yaml:7:11:") && Catch::Contains("unknown cell 'Q'"));
  CHECK_THAT(error_of(replace_line(kTiny, 7, "    .  RB .")), Catch::Contains("tiny.yaml:7:8:"));
  CHECK_THAT(error_of(replace_line(kTiny, 7, "    .  R")),
             Catch::Contains("tiny.yaml:7:") && Catch::Contains("has 2 cells, the first row has 3"));
  CHECK_THAT(error_of(replace_line(kTiny, 10, "    .  R  B  .")),
             Catch::Contains("tiny.yaml:10:") && Catch::Contains("has 4 cells"));
  // Same rows in B but a third row: another frame.
  CHECK_THAT(error_of(replace_line(kTiny, 10, "    .  R  B\n    .  .  .")),
             Catch::Contains("tiny.yaml:8:") && Catch::Contains("same frame"));
  CHECK_THAT(error_of(replace_line(replace_line(replace_line(kTiny, 5, "  A: [1, 2]"), 6, ""), 7, "")),
             Catch::Contains("tiny.yaml:5:6:") && Catch::Contains("text block"));
  // A plain scalar would fold the rows into one: only a literal block is a grid.
  CHECK_THAT(error_of(replace_line(kTiny, 5, "  A:")), Catch::Contains("tiny.yaml:6:5:") && Catch::Contains("literal text block"));
  CHECK_THAT(error_of(replace_line(kTiny, 9, "    .  .  .")),  // B's G removed: A and B are the same
             Catch::Contains("same configuration as A"));
}

TEST_CASE("Fields are checked: unknown, repeated, missing, wrong type or out of range") {
  CHECK_THAT(error_of(kTiny + "colour: red\n"), Catch::Contains("tiny.yaml:15:1:") && Catch::Contains("unknown field 'colour'"));
  CHECK_THAT(error_of(kTiny + "robots: 3\n"), Catch::Contains("tiny.yaml:15:1:") && Catch::Contains("'robots' is given twice"));
  CHECK_THAT(error_of(replace_line(kTiny, 8, "  A: |")), Catch::Contains("tiny.yaml:8:3:") && Catch::Contains("given twice"));
  CHECK_THAT(error_of(replace_line(kTiny, 11, "")), Catch::Contains("no `start` field"));
  CHECK_THAT(error_of(replace_line(kTiny, 1, "format: mrsc/1")), Catch::Contains("tiny.yaml:1:9:") && Catch::Contains("unsupported format"));
  CHECK_THAT(error_of(replace_line(kTiny, 3, "robots: 0")), Catch::Contains("tiny.yaml:3:9:"));
  CHECK_THAT(error_of(replace_line(kTiny, 3, "robots: two")), Catch::Contains("tiny.yaml:3:9:"));
  CHECK_THAT(error_of(replace_line(kTiny, 11, "start: C")), Catch::Contains("tiny.yaml:11:8:") && Catch::Contains("'C' is not a state"));
  CHECK_THAT(error_of(replace_line(kTiny, 12, "terminal: [B, B]")), Catch::Contains("listed twice"));
  CHECK_THAT(error_of(replace_line(kTiny, 12, "terminal: [A]")), Catch::Contains("tiny.yaml:5:3:") && Catch::Contains("start state A is terminal"));
  CHECK_THAT(error_of(replace_line(kTiny, 10, "    .  R  B\n  C: |\n    .  .  .\n    .  .  R")),
             Catch::Contains("tiny.yaml:11:3:") && Catch::Contains("C has no path to a terminal"));
  CHECK_THAT(error_of(replace_line(kTiny, 5, "  fail: |")), Catch::Contains("tiny.yaml:5:3:") && Catch::Contains("outcome keyword"));
  CHECK_THAT(error_of(replace_line(kTiny, 5, "  \"A B\": |")), Catch::Contains("tiny.yaml:5:3:"));
  CHECK_THAT(error_of(kTiny + "noise: {perceive: 0}\n"), Catch::Contains("tiny.yaml:15:19:") && Catch::Contains("greater than 0"));
  CHECK_THAT(error_of(kTiny + "noise: {flush_success: 1.5}\n"), Catch::Contains("tiny.yaml:15:24:"));
  CHECK_THAT(error_of(kTiny + "noise: {flush_success: often}\n"), Catch::Contains("not a probability"));
  CHECK_THAT(error_of(kTiny + "noise: {misread: maybe}\n"), Catch::Contains("tiny.yaml:15:18:"));
  CHECK_THAT(error_of(kTiny + "noise: {blur: 1}\n"), Catch::Contains("tiny.yaml:15:9:") && Catch::Contains("unknown field 'blur'"));
  CHECK_THAT(error_of(kTiny + "noise: sometimes\n"), Catch::Contains("tiny.yaml:15:8:"));
  CHECK_THAT(error_of(kTiny + "noise: {enabled: false, corner_success: 0.5}\n"), Catch::Contains("contradicts"));
}

TEST_CASE("Edges are checked against the geometry") {
  SECTION("a malformed action name") {
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B, \"<G FLUSH RIGHT R B>\"]")),
               Catch::Contains("tiny.yaml:14:12:") && Catch::Contains("expected a placement"));
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B, \"<P RIGHT FLUSH R B>\"]")), Catch::Contains("unknown colour 'P'"));
  }
  SECTION("the wrong colour") {
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B, \"<Y RIGHT FLUSH R B>\"]")),
               Catch::Contains("tiny.yaml:14:12:") && Catch::Contains("places a Y brick, but B adds G at row 1, column 2"));
  }
  SECTION("the wrong side") {
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B, \"<G LEFT FLUSH R B>\"]")),
               Catch::Contains("puts its brick at row 1, column 3, but B adds it at row 1, column 2"));
  }
  SECTION("a trigger the parent does not show") {
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B, \"<G CORNER R B>\"]")),
               Catch::Contains("<CORNER R B> site, but A has none (its sites: <FLUSH B R>, <FLUSH R B>)"));
  }
  SECTION("not exactly one added brick") {
    CHECK_THAT(error_of(replace_line(kTiny, 9, "    .  G  G")), Catch::Contains("tiny.yaml:14:5:") && Catch::Contains("2 cells differ"));
    CHECK_THAT(error_of(replace_line(kTiny, 10, "    .  R  .")), Catch::Contains("removes the brick B at row 2, column 3"));
  }
  SECTION("listed twice, from a terminal, or a loop") {
    CHECK_THAT(error_of(kTiny + "  - [A, B, \"<G RIGHT FLUSH R B>\"]\n"), Catch::Contains("tiny.yaml:15:5:") && Catch::Contains("listed twice"));
    CHECK_THAT(error_of(kTiny + "  - [A, A, \"<G RIGHT FLUSH R B>\"]\n"), Catch::Contains("another state"));
    CHECK_THAT(error_of(kTiny + "  - [B, A, \"<G RIGHT FLUSH R B>\"]\n"), Catch::Contains("terminal"));
  }
  SECTION("an edge that is not a triple") {
    CHECK_THAT(error_of(replace_line(kTiny, 14, "  - [A, B]")), Catch::Contains("tiny.yaml:14:5:"));
  }
}

TEST_CASE("Syntax errors, empty files and missing files are input errors") {
  CHECK_THAT(error_of("format: [mrsc-construction/1\n"), Catch::Contains("tiny.yaml:2:") && Catch::Contains("YAML syntax"));
  CHECK_THAT(error_of(""), Catch::Contains("tiny.yaml:1:1:"));
  CHECK_THAT(error_of("- 1\n- 2\n"), Catch::Contains("mapping"));
  CHECK_THROWS_AS(read_layout_file("/nonexistent/layout.yaml"), InputError);
}

TEST_CASE("Damaged layouts never crash the reader: each reads or is an InputError") {
  std::ifstream in(example_path("task2.yaml"));
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string base = buf.str();
  std::mt19937 rng(7);
  const std::string alphabet = " .:-[]{}|\"'\n#RGBYCl<>0123456789,S";
  int read = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = base;
    std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1), pick(0, alphabet.size() - 1);
    std::uniform_int_distribution<int> kind(0, 2), count(1, 4);
    for (int k = count(rng); k > 0; --k) {
      const std::size_t p = pos(rng) % text.size();
      switch (kind(rng)) {
        case 0: text.erase(p, 1); break;
        case 1: text.insert(p, 1, alphabet[pick(rng)]); break;
        default: text[p] = alphabet[pick(rng)]; break;
      }
    }
    try {
      const Layout l = read_layout_string(text, "damaged.yaml");
      build_model(l, {});
      ++read;
    } catch (const InputError&) {
      ++rejected;
    }
  }
  CHECK(read + rejected == 400);
  CHECK(rejected > 0);
}

TEST_CASE("a layout whose first field is not `format` is refused, as docs/construction.md says (issue 12, 9)") {
  const std::string moved = replace_line(replace_line(kTiny, 1, "name: tiny"), 2, "format: mrsc-construction/1");
  CHECK_THAT(error_of(moved), Catch::StartsWith("tiny.yaml:1:1: error: the first field of a layout file must be `format: mrsc-construction/1`, found `name`"));
}

TEST_CASE("a layout file is read with the model reader's checks: one document, UTF-8, the input limit (issue 12)") {
  CHECK_THAT(error_of(kTiny + "---\nname: again\n"), Catch::StartsWith("tiny.yaml:15:1: error: a second YAML document"));
  CHECK_THAT(error_of(replace_line(kTiny, 2, "name: t\xffny")), Catch::StartsWith("tiny.yaml:2:8: error: the file is not valid UTF-8"));
  CHECK_THROWS_WITH(read_layout_file("/dev/zero", 1000), Catch::Contains("larger than the input limit of 1000 bytes"));
}
