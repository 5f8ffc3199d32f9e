// Text rendering of layouts and sites for `mrsc construction --show` (lib/construction/Show.hpp).
// Rows and columns are numbered from 1 in the drawn frame; 0 and size+1 are just outside it.
#include "mrsc/construction/Show.hpp"

#include <algorithm>
#include <cstdio>

namespace mrsc::construction {
namespace {

std::string brick_text(const Grid& g, Cell c) {
  return std::string(colour_name(*g.at(c))) + " (" + cell_text(c) + ")";
}

std::string diagonal(Direction a, Direction b) {
  // North/south first: "south-west".
  auto ns = [](Direction d) { return d == Direction::North || d == Direction::South; };
  if (!ns(a)) std::swap(a, b);
  return std::string(direction_name(a)) + "-" + std::string(direction_name(b));
}

}  // namespace

std::string site_description(const Grid& grid, const Site& s) {
  const std::string sides = brick_text(grid, s.right_brick) + " on the right, " + brick_text(grid, s.left_brick) + " on the left";
  if (s.observation.kind == SiteKind::Flush) {
    return "from the " + std::string(direction_name(opposite(s.toward_right))) + ", facing " +
           std::string(direction_name(s.toward_right)) + ": " + sides;
  }
  return "in the nook at " + cell_text(s.right_front) + ", facing " + diagonal(s.toward_left, s.toward_right) + ": " + sides;
}

std::string grid_text(const Grid& g, const std::string& indent) {
  std::string out = indent + "    ";
  char buf[16];
  for (int k = 0; k < g.cols(); ++k) {
    std::snprintf(buf, sizeof buf, "%3d", k + 1);
    out += buf;
  }
  out += "\n";
  for (int r = 0; r < g.rows(); ++r) {
    std::snprintf(buf, sizeof buf, "%4d", r + 1);
    out += indent + buf;
    for (int k = 0; k < g.cols(); ++k) {
      auto c = g.at({r, k});
      std::snprintf(buf, sizeof buf, "%3s", c ? std::string(colour_name(*c)).c_str() : ".");
      out += buf;
    }
    out += "\n";
  }
  return out;
}

std::string show_text(const Layout& layout) {
  std::string out;
  out += (layout.name.empty() ? std::string("(unnamed layout)") : layout.name) + ": " +
         std::to_string(layout.states.size()) + " states, " + std::to_string(layout.edges.size()) + " edges\n";
  for (std::size_t i = 0; i < layout.states.size(); ++i) {
    const LayoutState& st = layout.states[i];
    std::string role;
    if (static_cast<int>(i) == layout.start) role += "start";
    if (layout.is_terminal(static_cast<int>(i))) role += role.empty() ? "terminal" : ", terminal";
    out += "\n" + st.name + (role.empty() ? "" : " (" + role + ")") + "\n";
    out += grid_text(st.grid);
    const auto ss = sites(st.grid);
    out += "  " + std::to_string(ss.size()) + (ss.size() == 1 ? " site" : " sites") + (ss.empty() ? "\n" : ":\n");
    std::size_t width = 0;
    for (const auto& s : ss) width = std::max(width, s.observation.name().size());
    for (const auto& s : ss) {
      std::string name = s.observation.name();
      name.resize(width, ' ');
      out += "    " + name + "  " + site_description(st.grid, s) + "\n";
    }
    std::string edges;
    for (const auto& e : layout.edges)
      if (e.from == static_cast<int>(i))
        edges += "    -> " + layout.states[static_cast<std::size_t>(e.to)].name + " by " + e.action.name() + "\n";
    if (!edges.empty()) out += "  edges:\n" + edges;
  }
  return out;
}

}  // namespace mrsc::construction
