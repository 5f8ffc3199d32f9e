// Reads a `mrsc-construction/1` layout file (docs/construction.md, "Layout format") into a Layout.
// Every problem is an InputError at file:line:column: unknown or repeated fields, bad grids, names, numbers.
#include "mrsc/construction/Layout.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/model/Probability.hpp"
#include "mrsc/parse/YamlNodes.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <map>
#include <set>
#include <sstream>

namespace mrsc::construction {
namespace {

constexpr int kMaxEdges = 20000;
constexpr int kMaxRobots = 1000000;  // as mrsc's --robots

// The file text split in lines, to find the column of a grid cell inside a block scalar.
class Source {
public:
  Source(std::string file, const std::string& text) : file_(std::move(file)) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(std::move(line));
      start = end + 1;
    }
    text_ = &text;
  }
  const std::string& file() const { return file_; }
  SourceLoc at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }
  SourceLoc at_line(int line0, int column0) const { return {file_, line0 + 1, column0 + 1}; }
  // A literal block scalar ("|") keeps its lines, so its cells can be located exactly.
  bool is_literal_block(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.pos >= 0 && static_cast<std::size_t>(m.pos) < text_->size() && (*text_)[static_cast<std::size_t>(m.pos)] == '|';
  }
  const std::string* line(int line0) const {
    if (line0 < 0 || line0 >= static_cast<int>(lines_.size())) return nullptr;
    return &lines_[static_cast<std::size_t>(line0)];
  }

private:
  std::string file_;
  const std::string* text_ = nullptr;
  std::vector<std::string> lines_;
};

[[noreturn]] void fail(const SourceLoc& loc, const std::string& message) { throw InputError(loc, message); }

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

// The entries of a mapping by key, rejecting repeated and unknown keys.
std::map<std::string, std::pair<YAML::Node, YAML::Node>> fields(const Source& src, const YAML::Node& map,
                                                                const std::vector<std::string>& allowed,
                                                                const std::string& what) {
  std::map<std::string, std::pair<YAML::Node, YAML::Node>> out;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail(src.at(key), what + ": a key must be a plain name");
    const std::string& k = key.Scalar();
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (!known && !allowed.empty()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(src.at(key), "unknown field '" + k + "' in " + what + " (expected " + list + ")");
    }
    if (out.count(k)) {
      fail(src.at(key), "'" + k + "' is given twice in " + what + " (first at line " +
                            std::to_string(src.at(out.at(k).first).line) + ")");
    }
    out.emplace(k, std::make_pair(key, it->second));
  }
  return out;
}

std::string scalar(const Source& src, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(src.at(n), what + " must be a single value, found " + kind_of(n));
  return n.Scalar();
}

mpq_class probability(const Source& src, const YAML::Node& n, const std::string& what, bool allow_zero) {
  const std::string text = scalar(src, n, what);
  std::string why;
  auto p = Probability::parse(text, &why);
  if (!p) fail(src.at(n), what + ": '" + text + "' is not a probability (" + why + ")");
  const mpq_class& q = p->exact();
  if (q < 0 || q > 1 || (!allow_zero && q == 0))
    fail(src.at(n), what + " must be " + (allow_zero ? "between 0 and 1" : "greater than 0 and at most 1") +
                        ", got " + text);
  return q;
}

// A state name is written into the model file as a key and in rules: keep it a plain word.
void check_state_name(const Source& src, const YAML::Node& n, const std::string& name) {
  if (name.empty()) fail(src.at(n), "a state name must not be empty");
  if (name.size() > 100) fail(src.at(n), "state name is too long (at most 100 characters)");
  for (char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) fail(src.at(n), "state name '" + name + "' may use only letters, digits, '_', '-' and '.'");
  }
  if (name == "fail" || name == "stay")
    fail(src.at(n), "'" + name + "' is an outcome keyword of the model format and cannot name a state");
}

// One grid: rows of cells separated by blanks, '.' for empty; blank lines before and after are ignored.
Grid read_grid(const Source& src, const YAML::Node& n, const std::string& state) {
  if (!n.IsScalar())
    fail(src.at(n), "state " + state + ": expected a grid drawn as a text block (state: |), found " + kind_of(n));
  // Only a literal block keeps the rows apart: a plain multi-line scalar would fold them into one.
  if (!src.is_literal_block(n))
    fail(src.at(n), "state " + state + ": draw the grid as a literal text block (`" + state + ": |` and then its rows)");
  const SourceLoc whole = src.at(n);
  std::vector<std::string> lines;
  {
    std::string line;
    std::istringstream in(n.Scalar());
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
  }
  auto blank = [](const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; };
  std::size_t first = 0, last = lines.size();
  while (first < last && blank(lines[first])) ++first;
  while (last > first && blank(lines[last - 1])) --last;
  if (first == last) fail(whole, "state " + state + ": the grid is empty");
  if (last - first > static_cast<std::size_t>(kMaxFrameSide))
    fail(whole, "state " + state + ": the grid has more than " + std::to_string(kMaxFrameSide) + " rows");

  // The file position of line i of the block, and of a cell starting at offset k in it.
  auto loc = [&](std::size_t i, std::size_t k) -> SourceLoc {
    const int line0 = static_cast<int>(n.Mark().line) + 1 + static_cast<int>(i);
    const std::string* raw = src.line(line0);
    if (!raw || raw->size() < lines[i].size() || raw->compare(raw->size() - lines[i].size(), lines[i].size(), lines[i]) != 0)
      return src.at_line(line0, 0);
    return src.at_line(line0, static_cast<int>(raw->size() - lines[i].size() + k));
  };

  std::vector<std::vector<std::optional<Colour>>> rows;
  std::size_t width = 0;
  for (std::size_t i = first; i < last; ++i) {
    if (blank(lines[i])) fail(loc(i, 0), "state " + state + ": blank line inside the grid");
    std::vector<std::optional<Colour>> row;
    const std::string& s = lines[i];
    std::size_t k = 0;
    while (k < s.size()) {
      while (k < s.size() && (s[k] == ' ' || s[k] == '\t')) ++k;
      if (k >= s.size()) break;
      std::size_t e = k;
      while (e < s.size() && s[e] != ' ' && s[e] != '\t') ++e;
      const std::string token = s.substr(k, e - k);
      if (token == ".") {
        row.push_back(std::nullopt);
      } else if (auto c = parse_colour(token)) {
        row.push_back(*c);
      } else {
        fail(loc(i, k), "state " + state + ": unknown cell '" + token +
                            "' (a cell is '.' or a colour R, G, B, Y, C, Bl; cells are separated by blanks)");
      }
      if (row.size() > static_cast<std::size_t>(kMaxFrameSide))
        fail(loc(i, k), "state " + state + ": a row has more than " + std::to_string(kMaxFrameSide) + " cells");
      k = e;
    }
    if (i == first) {
      width = row.size();
    } else if (row.size() != width) {
      fail(loc(i, 0), "state " + state + ": this row has " + std::to_string(row.size()) + " cells, the first row has " +
                          std::to_string(width));
    }
    rows.push_back(std::move(row));
  }
  Grid g(static_cast<int>(rows.size()), static_cast<int>(width));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < width; ++k) g.set({static_cast<int>(r), static_cast<int>(k)}, rows[r][k]);
  return g;
}

Noise read_noise(const Source& src, const YAML::Node& n) {
  Noise noise;
  if (n.IsScalar()) {
    const std::string& v = n.Scalar();
    if (v == "off") return noise.switched_off();
    if (v == "on") return noise;
    fail(src.at(n), "noise must be 'on', 'off' or a mapping of noise parameters, found '" + v + "'");
  }
  if (!n.IsMap()) fail(src.at(n), "noise must be 'on', 'off' or a mapping of noise parameters, found " + kind_of(n));
  const auto f = fields(src, n,
                        {"enabled", "perceive", "flush_as_corner", "corner_as_flush", "flush_success", "corner_success",
                         "misread"},
                        "noise");
  if (f.count("enabled")) {
    const YAML::Node& v = f.at("enabled").second;
    const std::string e = scalar(src, v, "noise.enabled");
    if (e == "false") {
      noise = noise.switched_off();
      for (const char* k : {"flush_as_corner", "corner_as_flush", "flush_success", "corner_success"})
        if (f.count(k))
          fail(src.at(f.at(k).first), std::string("noise.") + k + " contradicts 'enabled: false' (which sets it)");
    } else if (e != "true") {
      fail(src.at(v), "noise.enabled must be true or false, found '" + e + "'");
    }
  }
  if (f.count("perceive")) noise.perceive = probability(src, f.at("perceive").second, "noise.perceive", false);
  if (f.count("flush_as_corner"))
    noise.flush_as_corner = probability(src, f.at("flush_as_corner").second, "noise.flush_as_corner", true);
  if (f.count("corner_as_flush"))
    noise.corner_as_flush = probability(src, f.at("corner_as_flush").second, "noise.corner_as_flush", true);
  if (f.count("flush_success"))
    noise.flush_success = probability(src, f.at("flush_success").second, "noise.flush_success", true);
  if (f.count("corner_success"))
    noise.corner_success = probability(src, f.at("corner_success").second, "noise.corner_success", true);
  if (f.count("misread")) {
    const YAML::Node& v = f.at("misread").second;
    const std::string m = scalar(src, v, "noise.misread");
    if (m == "fail") noise.misread = MisreadPolicy::Fail;
    else if (m == "stay") noise.misread = MisreadPolicy::Stay;
    else fail(src.at(v), "noise.misread must be 'fail' or 'stay', found '" + m + "'");
  }
  return noise;
}

int read_state_ref(const Source& src, const Layout& layout, const YAML::Node& n, const std::string& what) {
  const std::string name = scalar(src, n, what);
  auto s = layout.find_state(name);
  if (!s) fail(src.at(n), what + ": '" + name + "' is not a state of `states`");
  return *s;
}

Layout read_document(const Source& src, const YAML::Node& root) {
  if (!root.IsMap()) fail(src.at(root).known() ? src.at(root) : SourceLoc{src.file(), 1, 1},
                          "a layout file must be a mapping with `format: mrsc-construction/1` first");
  const auto f = fields(src, root, {"format", "name", "robots", "states", "start", "terminal", "edges", "noise"},
                        "the layout");
  // docs/construction.md: `format` comes first, so a reader can tell the kind of file from its top.
  if (root.size() > 0 && root.begin()->first.IsScalar() && root.begin()->first.Scalar() != "format")
    fail(src.at(root.begin()->first), "the first field of a layout file must be `format: mrsc-construction/1`, found `" +
                                           root.begin()->first.Scalar() + "`");
  const SourceLoc top{src.file(), 1, 1};
  auto need = [&](const char* k) -> const YAML::Node& {
    if (!f.count(k)) fail(top, std::string("the layout has no `") + k + "` field");
    return f.at(k).second;
  };
  Layout layout;
  layout.file = src.file();

  const YAML::Node& format = need("format");
  if (scalar(src, format, "format") != "mrsc-construction/1")
    fail(src.at(format), "unsupported format '" + format.Scalar() + "' (expected mrsc-construction/1)");

  if (f.count("name")) layout.name = scalar(src, f.at("name").second, "name");

  if (f.count("robots")) {
    const YAML::Node& n = f.at("robots").second;
    const std::string text = scalar(src, n, "robots");
    long long v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < 1 || v > kMaxRobots)
      fail(src.at(n), "robots must be an integer between 1 and " + std::to_string(kMaxRobots) + ", got '" + text + "'");
    layout.robots = static_cast<int>(v);
    layout.robots_loc = src.at(n);
  }

  const YAML::Node& states = need("states");
  if (!states.IsMap() || states.size() == 0)
    fail(src.at(states), "states must be a mapping from state names to grids, found " + kind_of(states));
  fields(src, states, {}, "states");  // rejects a state drawn twice
  for (auto it = states.begin(); it != states.end(); ++it) {
    const std::string name = it->first.Scalar();
    check_state_name(src, it->first, name);
    if (static_cast<int>(layout.states.size()) >= kMaxLayoutStates)
      fail(src.at(it->first), "more than " + std::to_string(kMaxLayoutStates) + " states");
    LayoutState s;
    s.name = name;
    s.loc = src.at(it->first);
    s.grid = read_grid(src, it->second, name);
    if (!layout.states.empty()) {
      const Grid& g0 = layout.states.front().grid;
      if (s.grid.rows() != g0.rows() || s.grid.cols() != g0.cols())
        fail(src.at(it->second), "state " + name + " is drawn " + std::to_string(s.grid.rows()) + " x " +
                                     std::to_string(s.grid.cols()) + ", but " + layout.states.front().name + " is " +
                                     std::to_string(g0.rows()) + " x " + std::to_string(g0.cols()) +
                                     " (every state is drawn in the same frame)");
    }
    layout.states.push_back(std::move(s));
    const Grid& g = layout.states.back().grid;
    if (static_cast<long long>(layout.states.size()) * g.rows() * g.cols() > kMaxLayoutCells)
      fail(src.at(it->first), "the layout's states have more than " + std::to_string(kMaxLayoutCells) +
                                  " cells in all (states x rows x columns)");
  }

  layout.start = read_state_ref(src, layout, need("start"), "start");

  const YAML::Node& terminal = need("terminal");
  std::vector<YAML::Node> terms;
  if (terminal.IsScalar()) terms.push_back(terminal);
  else if (terminal.IsSequence()) for (const auto& t : terminal) terms.push_back(t);
  else fail(src.at(terminal), "terminal must be a state name or a list of them, found " + kind_of(terminal));
  if (terms.empty()) fail(src.at(terminal), "terminal must name at least one state");
  for (const auto& t : terms) {
    int s = read_state_ref(src, layout, t, "terminal");
    if (layout.is_terminal(s)) fail(src.at(t), "terminal state '" + t.Scalar() + "' is listed twice");
    layout.terminals.push_back(s);
  }

  const YAML::Node& edges = need("edges");
  if (!edges.IsSequence()) fail(src.at(edges), "edges must be a list of [from, to, action], found " + kind_of(edges));
  for (const auto& e : edges) {
    if (!e.IsSequence() || e.size() != 3)
      fail(src.at(e), "an edge is a list [from, to, action], found " + kind_of(e));
    if (static_cast<int>(layout.edges.size()) >= kMaxEdges)
      fail(src.at(e), "more than " + std::to_string(kMaxEdges) + " edges");
    LayoutEdge edge;
    edge.loc = src.at(e);
    edge.from = read_state_ref(src, layout, e[0], "edge source");
    edge.to = read_state_ref(src, layout, e[1], "edge target");
    const std::string action = scalar(src, e[2], "edge action");
    std::string why;
    auto p = Placement::parse(action, &why);
    if (!p) fail(src.at(e[2]), "edge action '" + action + "': " + why);
    edge.action = *p;
    edge.action_loc = src.at(e[2]);
    layout.edges.push_back(edge);
  }
  if (layout.edges.empty()) fail(src.at(edges), "edges must list at least one edge");

  if (f.count("noise")) {
    layout.noise = read_noise(src, f.at("noise").second);
    layout.noise_loc = src.at(f.at("noise").second);
  }
  return layout;
}

}  // namespace

Layout read_layout_string(const std::string& text, const std::string& file) {
  const Source src(file, text);
  // The model reader's loader: NUL bytes, invalid UTF-8, a second document and YAML errors alike.
  YAML::Node root = yaml::load(text, file);
  Layout layout;
  try {
    layout = read_document(src, root);
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on conversions we did not foresee; still a problem of the input.
    throw InputError(src.at_line(e.mark.line < 0 ? 0 : e.mark.line, e.mark.column < 0 ? 0 : e.mark.column), e.msg);
  }
  check_layout(layout);
  return layout;
}

Layout read_layout_file(const std::string& path, std::uint64_t max_bytes) {
  return read_layout_string(read_input_file(path, max_bytes), path);
}

}  // namespace mrsc::construction
