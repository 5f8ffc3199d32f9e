// A construction task as the user draws it (`format: mrsc-construction/1`, docs/construction.md):
// brick configurations on a grid, the task edges with the action that makes each, robots and noise.
#pragma once

#include "mrsc/construction/Grid.hpp"
#include "mrsc/construction/Vocabulary.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/model/SourceLoc.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace mrsc::construction {

// What a placement does when the robot misread its site (a FLUSH seen as a CORNER or the reverse):
// it puts a brick where none belongs (Fail, the default) or has no effect (Stay).
enum class MisreadPolicy { Fail, Stay };

// Sensing and acting noise, Sections 5.1.2.3-5.1.2.4, as exact rationals.
struct Noise {
  mpq_class perceive{1};               // a robot perceives the structure in a round (not in the paper)
  mpq_class flush_as_corner{23, 200};  // 0.115: a FLUSH site read as the CORNER of the same colours
  mpq_class corner_as_flush{1, 100};   // 0.01: a CORNER site read as the FLUSH one
  mpq_class flush_success{197, 200};   // 0.985: LEFT/RIGHT FLUSH placements
  mpq_class corner_success{39, 50};    // 0.78: CORNER placements
  MisreadPolicy misread = MisreadPolicy::Fail;

  // The same perceive and misread policy with no misreading and placements that always succeed.
  Noise switched_off() const;
  bool is_off() const;
};

struct LayoutState {
  std::string name;
  Grid grid;
  SourceLoc loc;  // where the state's name was written
};

// A task edge and the action that makes it; an edge listed twice with two actions is two entries.
struct LayoutEdge {
  int from = -1, to = -1;  // indices into Layout::states
  Placement action;
  SourceLoc loc;         // the edge entry
  SourceLoc action_loc;  // its action
};

struct Layout {
  std::string file;  // where it was read from, for messages
  std::string name;
  int robots = 1;
  SourceLoc robots_loc;
  std::vector<LayoutState> states;  // in file order
  int start = -1;
  std::vector<int> terminals;  // in file order
  std::vector<LayoutEdge> edges;
  Noise noise;
  SourceLoc noise_loc;

  std::optional<int> find_state(const std::string& name) const;
  bool is_terminal(int state) const;
};

// Limits that keep a layout's model small enough to build and write (docs/construction.md).
inline constexpr int kMaxFrameSide = 100;           // rows, and columns, of the frame
inline constexpr int kMaxLayoutStates = 2000;
inline constexpr long long kMaxLayoutCells = 250000;  // states x rows x columns

// Read and validate a layout (syntax, fields, grids, and the geometry of every edge: see
// check_layout). Throws InputError naming file:line:column.
Layout read_layout_file(const std::string& path, std::uint64_t max_bytes = kDefaultMaxInputBytes);
Layout read_layout_string(const std::string& text, const std::string& file = "<string>");

// The geometric checks on a layout built in memory or read from a file: equal frames, distinct
// configurations, every edge adds exactly one brick and its action, done at a site of the parent
// showing the action's trigger, puts that brick there. Throws InputError.
void check_layout(const Layout& layout);

// "row 2, column 3": a cell of the drawn frame, 1-based (row 0 and column 0 lie just outside it).
std::string cell_text(Cell c);

}  // namespace mrsc::construction
