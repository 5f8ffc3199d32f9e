// The observation sites of a brick configuration (docs/construction.md, "Geometry"): the exposed faces
// of edge-adjacent pairs (FLUSH) and the reachable nooks of concave corners (CORNER), Section 5.1.2.3.
#pragma once

#include "mrsc/construction/Grid.hpp"
#include "mrsc/construction/Vocabulary.hpp"

#include <optional>
#include <vector>

namespace mrsc::construction {

// One place where a robot can stand and see a pair of bricks.
struct Site {
  Observation observation;  // what the robot reads there when it reads correctly
  Cell right_brick;         // X, on the robot's right
  Cell left_brick;          // Y, on its left
  // FLUSH: the empty cells in front of X and of Y on the robot's side (where RIGHT and LEFT
  // placements go). CORNER: both are the nook (where the CORNER placement goes).
  Cell right_front;
  Cell left_front;
  // The way from the robot to X and to Y: the robot's heading for FLUSH (both equal); for CORNER
  // the two sides of the nook, the heading being the diagonal between them.
  Direction toward_right = Direction::North;
  Direction toward_left = Direction::North;

  friend bool operator==(const Site&, const Site&) = default;
};

// Empty cells connected (4-neighbour) to the outside of the frame, within the frame padded by one
// ring of empty cells: where robots can be. Indexed [row + 1][col + 1].
std::vector<std::vector<char>> reachable_cells(const Grid& grid);

// Every site of the configuration, sorted by observation name, then by position. A pair seen from
// both sides gives two sites; the same observation may occur at several sites.
std::vector<Site> sites(const Grid& grid);

// Where a placement made at this site puts its brick, when the site's true observation is the
// placement's trigger (a correct read); nullopt otherwise.
std::optional<Cell> placement_cell(const Site& site, const Placement& placement);

// The configuration with a brick of `colour` added at c, or nullopt when c is outside the frame
// (such a structure is no state of the layout) or not empty.
std::optional<Grid> with_brick(const Grid& grid, Cell c, Colour colour);

}  // namespace mrsc::construction
