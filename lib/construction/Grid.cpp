// The brick grid and its compass arithmetic (lib/construction/Grid.hpp).
// North is up, as the layouts draw it; the robot's right is clockwise of its heading.
#include "mrsc/construction/Grid.hpp"

#include <stdexcept>

namespace mrsc::construction {

std::string_view colour_name(Colour c) {
  switch (c) {
    case Colour::R: return "R";
    case Colour::G: return "G";
    case Colour::B: return "B";
    case Colour::Y: return "Y";
    case Colour::C: return "C";
    case Colour::Bl: return "Bl";
  }
  return "?";
}

std::optional<Colour> parse_colour(std::string_view s) {
  for (int i = 0; i < kColourCount; ++i) {
    auto c = static_cast<Colour>(i);
    if (colour_name(c) == s) return c;
  }
  return std::nullopt;
}

Cell step(Cell c, Direction d) {
  switch (d) {
    case Direction::North: return {c.row - 1, c.col};
    case Direction::East: return {c.row, c.col + 1};
    case Direction::South: return {c.row + 1, c.col};
    case Direction::West: return {c.row, c.col - 1};
  }
  return c;
}

Direction clockwise(Direction d) { return static_cast<Direction>((static_cast<int>(d) + 1) % 4); }
Direction opposite(Direction d) { return static_cast<Direction>((static_cast<int>(d) + 2) % 4); }

std::string_view direction_name(Direction d) {
  switch (d) {
    case Direction::North: return "north";
    case Direction::East: return "east";
    case Direction::South: return "south";
    case Direction::West: return "west";
  }
  return "?";
}

Grid::Grid(int rows, int cols) : rows_(rows), cols_(cols) {
  if (rows < 0 || cols < 0) throw std::invalid_argument("Grid: negative size");
  cells_.assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), -1);
}

std::optional<Colour> Grid::at(Cell c) const {
  if (!inside(c)) return std::nullopt;
  auto v = cells_[static_cast<std::size_t>(c.row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(c.col)];
  if (v < 0) return std::nullopt;
  return static_cast<Colour>(v);
}

void Grid::set(Cell c, std::optional<Colour> colour) {
  if (!inside(c)) throw std::out_of_range("Grid::set: cell outside the frame");
  cells_[static_cast<std::size_t>(c.row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(c.col)] =
      colour ? static_cast<std::int8_t>(*colour) : std::int8_t{-1};
}

int Grid::brick_count() const {
  int n = 0;
  for (auto v : cells_) n += v >= 0;
  return n;
}

}  // namespace mrsc::construction
