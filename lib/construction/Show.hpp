// Human-readable views of a layout for `mrsc construction --show`: every state's grid with its
// observation sites, so the geometry (docs/construction.md) can be checked by eye.
#pragma once

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/Sites.hpp"

#include <string>

namespace mrsc::construction {

// "from the north, facing south: R (row 2, column 2) on the right, B (row 2, column 3) on the left".
std::string site_description(const Grid& grid, const Site& site);

// The grid with row and column numbers, one line per row.
std::string grid_text(const Grid& grid, const std::string& indent = "  ");

// Every state of the layout: name, role, grid and sites.
std::string show_text(const Layout& layout);

}  // namespace mrsc::construction
