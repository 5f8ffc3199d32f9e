// The geometric validation of a layout (check_layout) and small Layout helpers (lib/construction/Layout.hpp).
// An edge must add exactly one brick, and its action, done at a site of the parent, must put it there.
#include "mrsc/construction/Layout.hpp"

#include "mrsc/construction/Sites.hpp"
#include "mrsc/model/Errors.hpp"

#include <map>
#include <optional>
#include <set>

namespace mrsc::construction {

Noise Noise::switched_off() const {
  Noise n = *this;
  n.flush_as_corner = 0;
  n.corner_as_flush = 0;
  n.flush_success = 1;
  n.corner_success = 1;
  return n;
}

bool Noise::is_off() const {
  return flush_as_corner == 0 && corner_as_flush == 0 && flush_success == 1 && corner_success == 1;
}

std::optional<int> Layout::find_state(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

bool Layout::is_terminal(int state) const {
  for (int t : terminals)
    if (t == state) return true;
  return false;
}

std::string cell_text(Cell c) { return "row " + std::to_string(c.row + 1) + ", column " + std::to_string(c.col + 1); }

namespace {

std::string site_list(const std::vector<Site>& ss) {
  if (ss.empty()) return "none";
  std::string out;
  for (const auto& s : ss) out += (out.empty() ? "" : ", ") + s.observation.name();
  return out;
}

void check_edge(const Layout& layout, const LayoutEdge& e, const std::vector<Site>& ss) {
  const LayoutState& from = layout.states.at(static_cast<std::size_t>(e.from));
  const LayoutState& to = layout.states.at(static_cast<std::size_t>(e.to));
  const std::string edge = "edge " + from.name + " -> " + to.name;
  if (e.from == e.to) throw InputError(e.loc, edge + ": an edge must lead to another state");
  if (layout.is_terminal(e.from))
    throw InputError(e.loc, edge + ": " + from.name + " is terminal, and the task ends there");

  // The configurations must differ by exactly one added brick (bricks are never removed).
  std::vector<Cell> added;
  for (int r = 0; r < from.grid.rows(); ++r) {
    for (int k = 0; k < from.grid.cols(); ++k) {
      const Cell c{r, k};
      const auto a = from.grid.at(c), b = to.grid.at(c);
      if (a == b) continue;
      if (a) {
        throw InputError(e.loc, edge + ": " + to.name + (b ? " changes" : " removes") + " the brick " +
                                    std::string(colour_name(*a)) + " at " + cell_text(c) + " (bricks are never moved or removed)");
      }
      added.push_back(c);
    }
  }
  if (added.size() != 1) {
    std::string cells;
    for (const auto& c : added) cells += (cells.empty() ? "" : "; ") + cell_text(c);
    throw InputError(e.loc, edge + ": the two configurations must differ by exactly one added brick, but " +
                                std::to_string(added.size()) + " cells differ" + (cells.empty() ? "" : " (" + cells + ")"));
  }
  const Cell cell = added.front();
  const Colour colour = *to.grid.at(cell);
  const std::string action = e.action.name();
  if (e.action.brick != colour) {
    throw InputError(e.action_loc, edge + ": the action " + action + " places a " +
                                       std::string(colour_name(e.action.brick)) + " brick, but " + to.name + " adds " +
                                       std::string(colour_name(colour)) + " at " + cell_text(cell));
  }
  std::vector<Cell> puts;
  for (const auto& s : ss) {
    if (auto c = placement_cell(s, e.action)) {
      if (*c == cell) return;
      puts.push_back(*c);
    }
  }
  const std::string trigger = e.action.trigger().name();
  if (puts.empty()) {
    throw InputError(e.action_loc, edge + ": the action " + action + " is made at a " + trigger + " site, but " +
                                       from.name + " has none (its sites: " + site_list(ss) + ")");
  }
  std::string where;
  for (const auto& c : puts) where += (where.empty() ? "" : "; ") + cell_text(c);
  throw InputError(e.action_loc, edge + ": the action " + action + " puts its brick at " + where + ", but " + to.name +
                                     " adds it at " + cell_text(cell));
}

}  // namespace

void check_layout(const Layout& layout) {
  const SourceLoc top{layout.file, 0, 0};
  if (layout.states.empty()) throw InputError(top, "the layout has no states");
  const Grid& g0 = layout.states.front().grid;
  if (g0.rows() == 0 || g0.cols() == 0) throw InputError(layout.states.front().loc, "the grid is empty");
  if (static_cast<long long>(layout.states.size()) * g0.rows() * g0.cols() > kMaxLayoutCells)
    throw InputError(top, "the layout has " + std::to_string(layout.states.size()) + " states of " +
                              std::to_string(g0.rows()) + " x " + std::to_string(g0.cols()) + " cells, more than " +
                              std::to_string(kMaxLayoutCells) + " cells in all");
  std::map<Grid, int> seen;
  std::set<std::string> names;
  for (std::size_t i = 0; i < layout.states.size(); ++i) {
    const LayoutState& s = layout.states[i];
    if (!names.insert(s.name).second) throw InputError(s.loc, "state " + s.name + " is defined twice");
    if (s.grid.rows() != g0.rows() || s.grid.cols() != g0.cols())
      throw InputError(s.loc, "state " + s.name + " is drawn in a frame of another size than " + layout.states.front().name);
    auto [it, fresh] = seen.emplace(s.grid, static_cast<int>(i));
    if (!fresh) {
      throw InputError(s.loc, "state " + s.name + " is the same configuration as " +
                                  layout.states.at(static_cast<std::size_t>(it->second)).name);
    }
  }
  const int n = static_cast<int>(layout.states.size());
  auto valid = [&](int s) { return s >= 0 && s < n; };
  if (!valid(layout.start)) throw InputError(top, "the layout has no valid start state");
  if (layout.terminals.empty()) throw InputError(top, "the layout has no terminal state");
  for (int t : layout.terminals)
    if (!valid(t)) throw InputError(top, "a terminal state is not a state of the layout");
  if (layout.is_terminal(layout.start))
    throw InputError(layout.states[static_cast<std::size_t>(layout.start)].loc,
                     "the start state " + layout.states[static_cast<std::size_t>(layout.start)].name +
                         " is terminal: the task would be complete before it starts");
  if (layout.edges.empty()) throw InputError(top, "the layout has no edges");
  // Each parent's sites once: a state may have many outgoing edges.
  std::vector<std::optional<std::vector<Site>>> site_cache(layout.states.size());
  std::set<std::pair<std::pair<int, int>, Placement>> listed;
  for (const auto& e : layout.edges) {
    if (!valid(e.from) || !valid(e.to)) throw InputError(e.loc, "an edge names a state that is not in the layout");
    if (!listed.insert({{e.from, e.to}, e.action}).second) {
      throw InputError(e.loc, "edge " + layout.states[static_cast<std::size_t>(e.from)].name + " -> " +
                                  layout.states[static_cast<std::size_t>(e.to)].name + " with " + e.action.name() +
                                  " is listed twice");
    }
    auto& ss = site_cache[static_cast<std::size_t>(e.from)];
    if (!ss) ss = sites(layout.states[static_cast<std::size_t>(e.from)].grid);
    check_edge(layout, e, *ss);
  }
  // Section 3.3: every task state has a path to a terminal state (search backwards from them).
  std::vector<char> ok(static_cast<std::size_t>(n), 0);
  std::vector<int> work(layout.terminals.begin(), layout.terminals.end());
  for (int t : work) ok[static_cast<std::size_t>(t)] = 1;
  while (!work.empty()) {
    const int v = work.back();
    work.pop_back();
    for (const auto& e : layout.edges)
      if (e.to == v && !ok[static_cast<std::size_t>(e.from)]) {
        ok[static_cast<std::size_t>(e.from)] = 1;
        work.push_back(e.from);
      }
  }
  for (int s = 0; s < n; ++s)
    if (!ok[static_cast<std::size_t>(s)])
      throw InputError(layout.states[static_cast<std::size_t>(s)].loc,
                       "state " + layout.states[static_cast<std::size_t>(s)].name +
                           " has no path to a terminal state along the edges (every task state needs one, Section 3.3)");
  const auto& p = layout.noise;
  auto in01 = [](const mpq_class& q) { return q >= 0 && q <= 1; };
  if (!(p.perceive > 0 && p.perceive <= 1) || !in01(p.flush_as_corner) || !in01(p.corner_as_flush) ||
      !in01(p.flush_success) || !in01(p.corner_success))
    throw InputError(layout.noise_loc.known() ? layout.noise_loc : top, "a noise parameter is outside its range");
}

}  // namespace mrsc::construction
