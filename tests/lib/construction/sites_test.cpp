// The observation sites computed from the geometry (docs/construction.md, "Geometry"): the README's
// worked example, the tables of docs/construction.md for every state, and symmetry properties.
#include "TestLayouts.hpp"

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/Sites.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <random>
#include <regex>

using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

using Names = std::vector<std::string>;

// The grid turned a quarter clockwise: north becomes east.
Grid rotated(const Grid& g) {
  Grid out(g.cols(), g.rows());
  for (int r = 0; r < g.rows(); ++r)
    for (int k = 0; k < g.cols(); ++k) out.set({k, g.rows() - 1 - r}, g.at({r, k}));
  return out;
}

// The grid mirrored east-west.
Grid mirrored(const Grid& g) {
  Grid out(g.rows(), g.cols());
  for (int r = 0; r < g.rows(); ++r)
    for (int k = 0; k < g.cols(); ++k) out.set({r, g.cols() - 1 - k}, g.at({r, k}));
  return out;
}

Names swapped_sides(const Names& names) {
  Names out;
  for (const auto& n : names) {
    auto o = Observation::parse(n).value();
    std::swap(o.right, o.left);
    out.push_back(o.name());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The "<!-- sites:TASK -->" table of docs/construction.md: state -> sorted site names.
std::map<std::string, Names> documented_sites(const std::string& task) {
  std::ifstream in(std::string(MRSC_SOURCE_DIR) + "/docs/construction.md");
  REQUIRE(in);
  std::map<std::string, Names> out;
  bool inside = false;
  const std::regex row(R"(^\| *([A-Za-z0-9][A-Za-z0-9_.-]*) *\| *(.*)\|\s*$)");
  const std::regex name("`(<[^`]*>)`");
  for (std::string line; std::getline(in, line);) {
    if (line.find("<!-- sites:" + task + " -->") != std::string::npos) inside = true;
    else if (inside && line.find("<!-- /sites -->") != std::string::npos) break;
    std::smatch m;
    if (!inside || !std::regex_match(line, m, row) || m[1] == "state") continue;
    Names names;
    const std::string cells = m[2];
    for (auto it = std::sregex_iterator(cells.begin(), cells.end(), name); it != std::sregex_iterator(); ++it)
      names.push_back((*it)[1]);
    std::sort(names.begin(), names.end());
    out[m[1]] = names;
  }
  return out;
}

}  // namespace

TEST_CASE("The README's worked example: S1, S2 and S3 of Task 1 show exactly the listed sites") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  CHECK(site_names(state_named(l, "S1").grid) == Names{"<FLUSH B R>", "<FLUSH R B>"});
  CHECK(site_names(state_named(l, "S2").grid) == Names{"<CORNER G B>", "<FLUSH B R>", "<FLUSH R G>"});
  CHECK(site_names(state_named(l, "S3").grid) == Names{"<FLUSH B R>", "<FLUSH G Y>", "<FLUSH R G>", "<FLUSH Y B>"});
}

TEST_CASE("The site tables of docs/construction.md match the tool for every state of both tasks") {
  for (const char* task : {"task1", "task2"}) {
    INFO(task);
    const Layout l = read_layout_file(example_path(std::string(task) + ".yaml"));
    const auto doc = documented_sites(task);
    REQUIRE(doc.size() == l.states.size());
    for (const auto& s : l.states) {
      INFO(s.name);
      REQUIRE(doc.count(s.name) == 1);
      CHECK(doc.at(s.name) == site_names(s.grid));
    }
  }
}

TEST_CASE("The visibility claims of Section 5.1.3.1 hold in the Task 1 layout") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  auto shows = [&](const std::string& state, const std::string& obs) {
    const auto names = site_names(state_named(l, state).grid);
    return std::find(names.begin(), names.end(), obs) != names.end();
  };
  for (int i = 1; i <= 11; ++i) {
    const std::string s = "S" + std::to_string(i);
    INFO(s);
    CHECK(shows(s, "<FLUSH B R>") == (i <= 3));            // "occurs in the first three states"
    CHECK(shows(s, "<FLUSH B G>") == (i == 5 || i == 6));  // "in the fifth and six task states"
    CHECK(shows(s, "<FLUSH G Y>") == (i >= 3));            // "in all but the first two"
  }
}

TEST_CASE("A lone wall shows its pair in both orders, and a single brick shows nothing") {
  CHECK(site_names(grid_of({"R B"})) == Names{"<FLUSH B R>", "<FLUSH R B>"});
  CHECK(site_names(grid_of({"R", "B"})) == Names{"<FLUSH B R>", "<FLUSH R B>"});
  CHECK(site_names(grid_of({"G"})).empty());
  CHECK(site_names(grid_of({". .", ". ."})).empty());
}

TEST_CASE("The robot's right is clockwise of its heading") {
  // R west of B, seen from the north (facing south, right = west): <FLUSH R B>, X on the right.
  const auto ss = sites(grid_of({"R B"}));
  const auto north = std::find_if(ss.begin(), ss.end(), [](const Site& s) { return s.right_front.row == -1; });
  REQUIRE(north != ss.end());
  CHECK(north->observation.name() == "<FLUSH R B>");
  CHECK(north->toward_right == Direction::South);
  CHECK(north->right_front == Cell{-1, 0});  // in front of R, where <Z RIGHT FLUSH R B> puts Z
  CHECK(north->left_front == Cell{-1, 1});
}

TEST_CASE("A nook needs the diagonal brick, and enclosed cells are no sites") {
  // Two bricks touching only diagonally: no concave L, no corner site.
  CHECK(site_names(grid_of({"R .", ". B"})).empty());
  // A ring of eight bricks around a hole: the inner faces and nooks are unreachable.
  const Grid ring = grid_of({"R R R", "R . R", "R R R"});
  for (const auto& s : sites(ring)) {
    INFO(s.observation.name());
    CHECK(!ring.inside(s.right_front));  // every site is outside the ring
  }
  CHECK(sites(ring).size() == 8);  // two flush faces on each outer side, no nook
}

TEST_CASE("Turning the structure does not change what robots see, and mirroring swaps right and left") {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 300; ++trial) {
    std::uniform_int_distribution<int> size(1, 5), colour(0, kColourCount - 1), coin(0, 2);
    Grid g(size(rng), size(rng));
    for (int r = 0; r < g.rows(); ++r)
      for (int k = 0; k < g.cols(); ++k)
        if (coin(rng) != 0) g.set({r, k}, static_cast<Colour>(colour(rng)));
    const Names base = site_names(g);
    CHECK(site_names(rotated(g)) == base);
    CHECK(site_names(rotated(rotated(g))) == base);
    CHECK(site_names(mirrored(g)) == swapped_sides(base));
  }
}

TEST_CASE("Placements go in front of X, in front of Y, or into the nook") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  for (const auto& e : l.edges) {
    const Grid& from = l.states.at(static_cast<std::size_t>(e.from)).grid;
    const Grid& to = l.states.at(static_cast<std::size_t>(e.to)).grid;
    int made = 0;
    for (const auto& s : sites(from))
      if (auto c = placement_cell(s, e.action))
        if (auto g = with_brick(from, *c, e.action.brick); g && *g == to) ++made;
    INFO(e.action.name());
    CHECK(made == 1);
  }
  // A placement at a site of another observation, or of the other kind, is no placement there.
  const auto ss = sites(grid_of({"R B"}));
  for (const auto& s : ss) {
    CHECK_FALSE(placement_cell(s, Placement::parse("<G CORNER R B>").value()));
    CHECK_FALSE(placement_cell(s, Placement::parse("<G RIGHT FLUSH R G>").value()));
  }
}
