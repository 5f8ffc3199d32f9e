// A brick configuration of the construction domain (Section 5.1.2.1): a grid of coloured cubic bricks.
// Cells outside the drawn frame are empty; every state of one layout is drawn in the same frame.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc::construction {

// The six brick colours of Section 5.1 (Red, Green, Blue, Yellow, Cyan, Black).
enum class Colour : std::int8_t { R, G, B, Y, C, Bl };
inline constexpr int kColourCount = 6;

std::string_view colour_name(Colour c);                 // "R" ... "Bl"
std::optional<Colour> parse_colour(std::string_view s);  // exact, case-sensitive

// A cell of the frame: row 0 is the northmost drawn row, column 0 the westmost. Cells just outside the
// frame (row -1, column cols()) are valid positions for a robot and for a placed brick.
struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
  friend auto operator<=>(const Cell&, const Cell&) = default;
};

// The four compass directions; the robot's right is the clockwise neighbour of the way it faces.
enum class Direction : std::int8_t { North, East, South, West };
Cell step(Cell c, Direction d);
Direction clockwise(Direction d);
Direction opposite(Direction d);
std::string_view direction_name(Direction d);  // "north" ...

class Grid {
public:
  Grid() = default;
  Grid(int rows, int cols);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool inside(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }

  // The brick at c, or nullopt when c is empty or outside the frame.
  std::optional<Colour> at(Cell c) const;
  bool brick(Cell c) const { return at(c).has_value(); }
  void set(Cell c, std::optional<Colour> colour);  // c must be inside the frame

  int brick_count() const;

  friend bool operator==(const Grid&, const Grid&) = default;
  friend auto operator<=>(const Grid&, const Grid&) = default;

private:
  int rows_ = 0, cols_ = 0;
  std::vector<std::int8_t> cells_;  // row-major; -1 empty, else the Colour
};

}  // namespace mrsc::construction
