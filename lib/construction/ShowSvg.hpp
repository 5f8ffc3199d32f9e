// The picture behind `mrsc construction --show --svg FILE`: every state of a layout drawn as a panel
// (its brick grid and where a robot stands at each observation site), one self-contained SVG file.
#pragma once

#include "mrsc/construction/Layout.hpp"

#include <string>

namespace mrsc::construction {

// Text made safe for XML character data and attribute values: & < > " ' escaped, and the control
// characters XML 1.0 forbids (all below U+0020 except tab, newline, return) replaced by U+FFFD.
std::string xml_escape(const std::string& text);

// One SVG document, no external CSS, fonts or images. Each state is a <g class="state"> panel in
// layout order, with its name and role (start, terminal), the frame and the ring of cells just
// outside it numbered as `--show` numbers them (0 and size+1 for the ring), each brick a
// <rect class="brick" data-row data-col> (1-based) filled with its colour and lettered, each site a
// <g class="site"> arrow in the cell(s) where the robot stands, pointing the way it faces, numbered
// as the legend under the grid lists the sites (the order of show_text), then the state's edges.
std::string show_svg(const Layout& layout);

}  // namespace mrsc::construction
