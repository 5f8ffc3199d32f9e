// Small helpers shared by the construction tests: paths of the examples and grids from text.
// Header-only so that each test file stays self-contained.
#pragma once

#include "mrsc/construction/Grid.hpp"
#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/Sites.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace mrsc::construction::test {

inline std::string example_path(const std::string& name) {
  return std::string(MRSC_SOURCE_DIR) + "/examples/construction/" + name;
}

// A grid from rows of blank-separated cells, as in a layout.
inline Grid grid_of(const std::vector<std::string>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows) {
    std::istringstream in(r);
    std::vector<std::string> row;
    for (std::string t; in >> t;) row.push_back(t);
    cells.push_back(row);
  }
  Grid g(static_cast<int>(cells.size()), cells.empty() ? 0 : static_cast<int>(cells[0].size()));
  for (std::size_t r = 0; r < cells.size(); ++r)
    for (std::size_t k = 0; k < cells[r].size(); ++k)
      if (cells[r][k] != ".") g.set({static_cast<int>(r), static_cast<int>(k)}, parse_colour(cells[r][k]).value());
  return g;
}

// The observation names of a grid's sites, sorted (a multiset).
inline std::vector<std::string> site_names(const Grid& g) {
  std::vector<std::string> out;
  for (const auto& s : sites(g)) out.push_back(s.observation.name());
  std::sort(out.begin(), out.end());
  return out;
}

inline const LayoutState& state_named(const Layout& l, const std::string& name) {
  return l.states.at(static_cast<std::size_t>(l.find_state(name).value()));
}

}  // namespace mrsc::construction::test
