// Reading layouts (docs/construction.md, "Layout format"): what is accepted, and that every kind of
// bad input is an InputError naming file:line:column, never a crash.
#include "TestLayouts.hpp"

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/ModelBuilder.hpp"
#include "mrsc/model/Errors.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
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

namespace {

// Generated layouts whose verdict is known by construction (issue 12). The generator draws only the
// raw output of std::mt19937_64, which the C++ standard defines exactly, reduced by `%` here, so
// the sequence of layouts is the same with every standard library (std::uniform_int_distribution is
// not specified and differs between them).
//
// Every layout is a chain S0 -> S1 -> ... -> SW in a frame of 2 rows and W columns (2 <= W <= 6):
// row 2 is a full wall c_1 .. c_W of distinct colours, in every state; S_k also has d_1 .. d_k on
// row 1, columns 1 .. k (any colours). Edge S_k -> S_{k+1} adds d_{k+1} at row 1, column k+1.
// By docs/construction.md, "Geometry" (the frame padded with a reachable ring; facing south the
// right is west, facing north it is east, facing east it is south, facing west it is north):
//   - the wall pair (c_i, c_{i+1}) gives <FLUSH c_{i+1} c_i> from the south (row 3, the ring)
//     always, and <FLUSH c_i c_{i+1}> from the north when row 1, columns i and i+1 are empty (i > k);
//   - the row-1 pair (d_i, d_{i+1}) gives <FLUSH d_i d_{i+1}> from the north (row 0, the ring);
//     from the south the wall is in the way;
//   - the vertical pair d_1 over c_1 gives <FLUSH c_1 d_1> from the west (column 0, the ring); the
//     pair d_W over c_W gives <FLUSH d_W c_W> from the east when k = W; every other vertical pair
//     has a brick beside it on both sides;
//   - for 1 <= k < W the only nook is row 1, column k+1 (west d_k, south c_{k+1}, diagonal c_k):
//     <CORNER d_k c_{k+1}>; S0 has no nook (row 1 is empty, so no empty cell has two
//     perpendicular brick neighbours).
// Hence the edge's correct actions: <d_1 RIGHT FLUSH c_1 c_2> for k = 0 (north of c_1); for k >= 1
// <d_{k+1} CORNER d_k c_{k+1}> (the nook), or <d_{k+1} RIGHT FLUSH c_{k+1} c_{k+2}> when k+2 <= W.
// One defect, or none, is injected, and the reader's verdict follows from it:
//   wrong colour:  the action's brick is not d_{k+1};
//   wrong side:    <d_{k+1} LEFT FLUSH c_{k+1} c_{k+2}> puts its brick at row 1, column k+2;
//   no trigger:    <d_1 CORNER c_1 c_2> in S0, which has no CORNER site;
//   unknown cell:  one cell written `Q`;
//   short row:     row 2 of one state loses its last cell;
//   start terminal: `terminal: [S0]`.
// No wall colour repeats, so no other site of a state shows the trigger of a LEFT/RIGHT FLUSH
// action on the wall with a placement on row 1 (row-1 pairs place on row 0, the west pair on
// column 0, the south sites on row 3).

struct Draw {
  std::mt19937_64 g;
  explicit Draw(std::uint64_t seed) : g(seed) {}
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(g() % n); }
};

enum class Defect { None, WrongColour, WrongSide, NoTrigger, UnknownCell, ShortRow, StartTerminal };

struct Generated {
  std::string text;
  int width = 0, robots = 1;
  Defect defect = Defect::None;
  std::vector<Colour> wall, top;             // c_1..c_W, d_1..d_W
  std::vector<std::string> actions;          // edge k's action, k = 0..W-1
  std::vector<std::string> expect_contains;  // for a defect: parts of the error message
};

std::string cname(Colour c) { return std::string(colour_name(c)); }
std::string sname(int k) { return "S" + std::to_string(k); }
std::string cell_at(int row, int col) { return "row " + std::to_string(row) + ", column " + std::to_string(col); }

// The sites of S_k by the derivation above, sorted.
std::vector<std::string> expected_sites(const Generated& g, int k) {
  const int w = g.width;
  auto c = [&](int i) { return cname(g.wall[static_cast<std::size_t>(i - 1)]); };
  auto d = [&](int i) { return cname(g.top[static_cast<std::size_t>(i - 1)]); };
  std::vector<std::string> out;
  for (int i = 1; i < w; ++i) {
    out.push_back("<FLUSH " + c(i + 1) + " " + c(i) + ">");
    if (i > k) out.push_back("<FLUSH " + c(i) + " " + c(i + 1) + ">");
  }
  for (int i = 1; i < k; ++i) out.push_back("<FLUSH " + d(i) + " " + d(i + 1) + ">");
  if (k >= 1) out.push_back("<FLUSH " + c(1) + " " + d(1) + ">");
  if (k == w) out.push_back("<FLUSH " + d(w) + " " + c(w) + ">");
  if (k >= 1 && k < w) out.push_back("<CORNER " + d(k) + " " + c(k + 1) + ">");
  std::sort(out.begin(), out.end());
  return out;
}

Generated generate(Draw& r) {
  Generated g;
  g.width = 2 + static_cast<int>(r.below(5));
  g.robots = 1 + static_cast<int>(r.below(3));
  const int w = g.width;
  std::vector<Colour> all{Colour::R, Colour::G, Colour::B, Colour::Y, Colour::C, Colour::Bl};
  for (int i = 0; i < w; ++i) {  // a partial Fisher-Yates shuffle: distinct wall colours
    std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(i) + r.below(all.size() - static_cast<std::size_t>(i))]);
    g.wall.push_back(all[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < w; ++i) g.top.push_back(static_cast<Colour>(r.below(kColourCount)));
  g.defect = static_cast<Defect>(r.below(7));
  auto c = [&](int i) { return cname(g.wall[static_cast<std::size_t>(i - 1)]); };
  auto d = [&](int i) { return cname(g.top[static_cast<std::size_t>(i - 1)]); };
  for (int k = 0; k < w; ++k) {
    if (k == 0) g.actions.push_back("<" + d(1) + " RIGHT FLUSH " + c(1) + " " + c(2) + ">");
    else if (k + 2 <= w && r.below(2) == 0) g.actions.push_back("<" + d(k + 1) + " RIGHT FLUSH " + c(k + 1) + " " + c(k + 2) + ">");
    else g.actions.push_back("<" + d(k + 1) + " CORNER " + d(k) + " " + c(k + 1) + ">");
  }
  // Line numbers: state j's name on 5 + 3j, its rows on 6 + 3j and 7 + 3j; then start, terminal,
  // `edges:`, and edge k on 11 + 3W + k.
  const std::string file = "generated.yaml:";
  auto edge_line = [&](int k) { return 11 + 3 * w + k; };
  auto action_col = [&](int k) {  // the opening quote of the action, 1-based
    return static_cast<int>(("  - [" + sname(k) + ", " + sname(k + 1) + ", ").size()) + 1;
  };
  int bad_state = -1, bad_col = -1;
  const int edge = w >= 2 ? static_cast<int>(r.below(static_cast<std::size_t>(w))) : 0;
  switch (g.defect) {
    case Defect::None: break;
    case Defect::WrongColour: {
      const Colour right = g.top[static_cast<std::size_t>(edge)];
      const Colour wrong = static_cast<Colour>((static_cast<int>(right) + 1 + static_cast<int>(r.below(5))) % kColourCount);
      std::string& a = g.actions[static_cast<std::size_t>(edge)];
      a = "<" + cname(wrong) + a.substr(a.find(' '));
      g.expect_contains = {file + std::to_string(edge_line(edge)) + ":" + std::to_string(action_col(edge)) + ": error: edge " +
                           sname(edge) + " -> " + sname(edge + 1) + ": the action " + a + " places a " + cname(wrong) +
                           " brick, but " + sname(edge + 1) + " adds " + cname(right) + " at " + cell_at(1, edge + 1)};
      break;
    }
    case Defect::WrongSide: {
      const int k = static_cast<int>(r.below(static_cast<std::size_t>(w - 1)));  // k + 2 <= W
      std::string& a = g.actions[static_cast<std::size_t>(k)];
      a = "<" + d(k + 1) + " LEFT FLUSH " + c(k + 1) + " " + c(k + 2) + ">";
      g.expect_contains = {file + std::to_string(edge_line(k)) + ":" + std::to_string(action_col(k)) + ": error: edge " +
                               sname(k) + " -> " + sname(k + 1) + ": the action " + a + " puts its brick at ",
                           cell_at(1, k + 2), ", but " + sname(k + 1) + " adds it at " + cell_at(1, k + 1)};
      break;
    }
    case Defect::NoTrigger: {
      std::string& a = g.actions[0];
      a = "<" + d(1) + " CORNER " + c(1) + " " + c(2) + ">";
      g.expect_contains = {file + std::to_string(edge_line(0)) + ":" + std::to_string(action_col(0)) +
                           ": error: edge S0 -> S1: the action " + a + " is made at a <CORNER " + c(1) + " " + c(2) +
                           "> site, but S0 has none (its sites: "};
      for (const auto& s : expected_sites(g, 0)) g.expect_contains.push_back(s);
      break;
    }
    case Defect::UnknownCell:
      bad_state = static_cast<int>(r.below(static_cast<std::size_t>(w + 1)));
      bad_col = static_cast<int>(r.below(static_cast<std::size_t>(w)));
      break;
    case Defect::ShortRow:
      bad_state = static_cast<int>(r.below(static_cast<std::size_t>(w + 1)));
      g.expect_contains = {file + std::to_string(7 + 3 * bad_state) + ":", ": error: state " + sname(bad_state) +
                           ": this row has " + std::to_string(w - 1) + " cells, the first row has " + std::to_string(w)};
      break;
    case Defect::StartTerminal:
      g.expect_contains = {file + "5:3: error: the start state S0 is terminal: the task would be complete before it starts"};
      break;
  }
  std::string t = "format: mrsc-construction/1\nname: generated\nrobots: " + std::to_string(g.robots) + "\nstates:\n";
  for (int j = 0; j <= w; ++j) {
    t += "  " + sname(j) + ": |\n";
    std::vector<std::string> row1, row2;
    for (int i = 1; i <= w; ++i) row1.push_back(i <= j ? d(i) : ".");
    for (int i = 1; i <= w; ++i) row2.push_back(c(i));
    if (j == bad_state && g.defect == Defect::ShortRow) row2.pop_back();
    if (j == bad_state && g.defect == Defect::UnknownCell) {
      const bool on_wall = bad_col % 2 == 0;  // a defined choice of row
      (on_wall ? row2 : row1)[static_cast<std::size_t>(bad_col)] = "Q";
      std::vector<std::string>& row = on_wall ? row2 : row1;
      int col = 5;
      for (int i = 0; i < bad_col; ++i) col += static_cast<int>(row[static_cast<std::size_t>(i)].size()) + 1;
      g.expect_contains = {file + std::to_string(6 + 3 * j + (on_wall ? 1 : 0)) + ":" + std::to_string(col) +
                           ": error: state " + sname(j) + ": unknown cell 'Q'"};
    }
    for (const auto* row : {&row1, &row2}) {
      std::string line = "   ";
      for (const auto& cell : *row) line += " " + cell;
      t += line + "\n";
    }
  }
  t += "start: S0\n";
  t += g.defect == Defect::StartTerminal ? "terminal: [S0]\n" : "terminal: [" + sname(w) + "]\n";
  t += "edges:\n";
  for (int k = 0; k < w; ++k)
    t += "  - [" + sname(k) + ", " + sname(k + 1) + ", \"" + g.actions[static_cast<std::size_t>(k)] + "\"]\n";
  g.text = t;
  return g;
}

}  // namespace

TEST_CASE("Generated layouts give the verdict they were built to give: accepted with their sites, or the injected defect's error") {
  Draw r(12);
  std::vector<int> seen(7, 0);
  for (int trial = 0; trial < 300; ++trial) {
    const Generated g = generate(r);
    ++seen[static_cast<std::size_t>(g.defect)];
    INFO("trial " << trial << ", defect " << static_cast<int>(g.defect) << "\n" << g.text);
    std::string error;
    try {
      const Layout l = read_layout_string(g.text, "generated.yaml");
      if (g.defect == Defect::None) {
        CHECK(l.robots == g.robots);
        REQUIRE(l.states.size() == static_cast<std::size_t>(g.width) + 1);
        CHECK(l.start == 0);
        CHECK(l.terminals == std::vector<int>{g.width});
        REQUIRE(l.edges.size() == static_cast<std::size_t>(g.width));
        for (int k = 0; k <= g.width; ++k) {
          const Grid& grid = l.states[static_cast<std::size_t>(k)].grid;
          CHECK(grid.rows() == 2);
          CHECK(grid.cols() == g.width);
          for (int i = 0; i < g.width; ++i) {
            CHECK(grid.at({1, i}) == g.wall[static_cast<std::size_t>(i)]);
            if (i < k) CHECK(grid.at({0, i}) == g.top[static_cast<std::size_t>(i)]);
            else CHECK_FALSE(grid.at({0, i}).has_value());
          }
          CHECK(site_names(grid) == expected_sites(g, k));
        }
        for (int k = 0; k < g.width; ++k) {
          CHECK(l.edges[static_cast<std::size_t>(k)].from == k);
          CHECK(l.edges[static_cast<std::size_t>(k)].to == k + 1);
          CHECK(l.edges[static_cast<std::size_t>(k)].action.name() == g.actions[static_cast<std::size_t>(k)]);
        }
        const Model m = build_model(l, {});
        CHECK(m.state_count() == g.width + 1);
        CHECK(m.robots == g.robots);
      }
    } catch (const InputError& e) {
      error = e.what();
    }
    if (g.defect == Defect::None) {
      CHECK(error == "");
    } else {
      REQUIRE(error != "");
      for (const auto& part : g.expect_contains) CHECK_THAT(error, Catch::Contains(part));
      CHECK_THAT(error, Catch::StartsWith(g.expect_contains.front()));
    }
  }
  for (int d = 0; d < 7; ++d) CHECK(seen[static_cast<std::size_t>(d)] >= 20);  // every defect is drawn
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
