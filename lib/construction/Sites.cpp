// Computes the observation sites of a configuration from its geometry (lib/construction/Sites.hpp).
// Section 5.1.2.3 observations; the geometric reading is the one in ../shared/construction/README.md.
#include "mrsc/construction/Sites.hpp"

#include <algorithm>
#include <deque>
#include <tuple>

namespace mrsc::construction {
namespace {

constexpr Direction kDirections[] = {Direction::North, Direction::East, Direction::South, Direction::West};

class Reach {
public:
  explicit Reach(const Grid& g) : cells_(reachable_cells(g)) {}
  // An empty cell robots can get to (cells beyond the padding ring are never needed).
  bool open(Cell c) const {
    int r = c.row + 1, k = c.col + 1;
    if (r < 0 || k < 0 || r >= static_cast<int>(cells_.size()) || k >= static_cast<int>(cells_[0].size())) return false;
    return cells_[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)] != 0;
  }

private:
  std::vector<std::vector<char>> cells_;
};

}  // namespace

std::vector<std::vector<char>> reachable_cells(const Grid& grid) {
  const int rows = grid.rows() + 2, cols = grid.cols() + 2;
  std::vector<std::vector<char>> seen(static_cast<std::size_t>(rows), std::vector<char>(static_cast<std::size_t>(cols), 0));
  // The padding ring is empty and connected, so one flood fill from a corner of it finds everything.
  std::deque<Cell> queue{{-1, -1}};
  seen[0][0] = 1;
  while (!queue.empty()) {
    Cell c = queue.front();
    queue.pop_front();
    for (Direction d : kDirections) {
      Cell n = step(c, d);
      if (n.row < -1 || n.col < -1 || n.row > grid.rows() || n.col > grid.cols()) continue;
      auto& s = seen[static_cast<std::size_t>(n.row + 1)][static_cast<std::size_t>(n.col + 1)];
      if (s || grid.brick(n)) continue;
      s = 1;
      queue.push_back(n);
    }
  }
  return seen;
}

std::vector<Site> sites(const Grid& grid) {
  Reach reach(grid);
  std::vector<Site> out;
  for (int r = 0; r < grid.rows(); ++r) {
    for (int k = 0; k < grid.cols(); ++k) {
      const Cell p{r, k};
      if (!grid.brick(p)) continue;
      // FLUSH: the pair p, q = p + e (each pair once: e east or south), seen from either side n.
      for (Direction e : {Direction::East, Direction::South}) {
        const Cell q = step(p, e);
        if (!grid.brick(q)) continue;
        for (Direction n : {clockwise(e), opposite(clockwise(e))}) {
          if (!reach.open(step(p, n)) || !reach.open(step(q, n))) continue;
          const Direction heading = opposite(n);
          // The robot's right is clockwise of its heading: the brick lying that way is X.
          const bool q_is_right = clockwise(heading) == e;
          Site s;
          s.right_brick = q_is_right ? q : p;
          s.left_brick = q_is_right ? p : q;
          s.right_front = step(s.right_brick, n);
          s.left_front = step(s.left_brick, n);
          s.toward_right = s.toward_left = heading;
          s.observation = {SiteKind::Flush, *grid.at(s.right_brick), *grid.at(s.left_brick)};
          out.push_back(s);
        }
      }
    }
  }
  // CORNER: a reachable nook with bricks on two perpendicular sides and on the diagonal between them.
  for (int r = -1; r <= grid.rows(); ++r) {
    for (int k = -1; k <= grid.cols(); ++k) {
      const Cell nook{r, k};
      if (!reach.open(nook)) continue;
      for (Direction d1 : kDirections) {
        const Direction d2 = clockwise(d1);  // facing between d1 and d2, d2 is on the robot's right
        const Cell left = step(nook, d1), right = step(nook, d2), corner = step(step(nook, d1), d2);
        if (!grid.brick(left) || !grid.brick(right) || !grid.brick(corner)) continue;
        Site s;
        s.right_brick = right;
        s.left_brick = left;
        s.right_front = s.left_front = nook;
        s.toward_right = d2;
        s.toward_left = d1;
        s.observation = {SiteKind::Corner, *grid.at(right), *grid.at(left)};
        out.push_back(s);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Site& a, const Site& b) {
    auto key = [](const Site& s) {
      return std::make_tuple(s.observation.name(), s.right_brick, s.left_brick, s.right_front);
    };
    return key(a) < key(b);
  });
  return out;
}

std::optional<Cell> placement_cell(const Site& site, const Placement& placement) {
  if (site.observation != placement.trigger()) return std::nullopt;
  return placement.kind == PlacementKind::LeftFlush ? site.left_front : site.right_front;
}

std::optional<Grid> with_brick(const Grid& grid, Cell c, Colour colour) {
  if (!grid.inside(c) || grid.brick(c)) return std::nullopt;
  Grid g = grid;
  g.set(c, colour);
  return g;
}

}  // namespace mrsc::construction
