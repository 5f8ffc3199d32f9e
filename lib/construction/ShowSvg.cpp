// SVG rendering of a layout for `mrsc construction --show --svg` (lib/construction/ShowSvg.hpp).
// Presentation attributes only, no <style>: some viewers and converters ignore embedded CSS.
#include "mrsc/construction/ShowSvg.hpp"

#include "mrsc/construction/Show.hpp"
#include "mrsc/construction/Sites.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace mrsc::construction {
namespace {

// Every state is drawn in the same frame, so one set of measures serves all panels.
struct Metrics {
  int rows = 0, cols = 0;
  double cell = 28;      // side of a cell
  double band = 16;      // room for the row and column numbers
  double number_font = 10;
  bool every_number = true;  // small cells: only 1, every fifth and the last, and not the ring
  static constexpr double pad = 10, title = 22, line = 14, char_width = 6.7;
  double grid_left() const { return pad + band; }
  double grid_top() const { return pad + title + band; }
  double grid_width() const { return (cols + 2) * cell; }
  double grid_height() const { return (rows + 2) * cell; }
  double legend_top() const { return grid_top() + grid_height() + 18; }
};

Metrics metrics(const Layout& layout) {
  Metrics m;
  if (!layout.states.empty()) {
    m.rows = layout.states.front().grid.rows();
    m.cols = layout.states.front().grid.cols();
  }
  // Task-sized frames get 28-pixel cells; a 100 x 100 frame still fits a panel about 600 pixels wide.
  const int side = std::max(m.rows, m.cols) + 2;
  m.cell = std::clamp(std::floor(600.0 / side), 6.0, 28.0);
  m.every_number = m.cell >= 14;
  m.band = m.every_number ? 16 : 12;
  m.number_font = m.every_number ? 10 : 7;
  return m;
}

// Coordinates with at most one decimal, "12" rather than "12.0", to keep large files small.
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  if (s == "-0") s = "0";
  return s;
}

const char* fill_of(Colour c) {
  switch (c) {
    case Colour::R: return "#d62728";
    case Colour::G: return "#2ca02c";
    case Colour::B: return "#1f5fb4";
    case Colour::Y: return "#f5d30f";
    case Colour::C: return "#3fd0e0";
    case Colour::Bl: return "#222222";
  }
  return "#888888";
}

// Yellow and cyan are light: their letters are black, the others white.
const char* letter_of(Colour c) { return c == Colour::Y || c == Colour::C ? "#000000" : "#ffffff"; }

struct Vec {
  double x = 0, y = 0;
};

Vec unit(Direction d) {
  switch (d) {
    case Direction::North: return {0, -1};
    case Direction::East: return {1, 0};
    case Direction::South: return {0, 1};
    case Direction::West: return {-1, 0};
  }
  return {};
}

std::string role_of(const Layout& layout, int i) {
  std::string role;
  if (i == layout.start) role += "start";
  if (layout.is_terminal(i)) role += role.empty() ? "terminal" : ", terminal";
  return role;
}

// The legend under a state's grid: its sites, numbered as the arrows, then its edges.
std::vector<std::string> legend(const Layout& layout, int i, const std::vector<Site>& ss) {
  std::vector<std::string> lines;
  if (ss.empty()) lines.push_back("no sites");
  // Numbers right-aligned, so that the observations line up in the monospace legend.
  const std::size_t digits = std::to_string(ss.size()).size();
  for (std::size_t k = 0; k < ss.size(); ++k) {
    std::string n = std::to_string(k + 1);
    lines.push_back(std::string(digits - n.size(), ' ') + n + "  " + ss[k].observation.name());
  }
  for (const auto& e : layout.edges)
    if (e.from == i) lines.push_back("\xE2\x86\x92 " + layout.states[static_cast<std::size_t>(e.to)].name + " by " + e.action.name());
  return lines;
}

// Characters of UTF-8 text (the width estimate counts code points, not bytes).
std::size_t length(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

class Writer {
public:
  explicit Writer(const Metrics& m) : m_(m) {}
  std::string out;

  void text(double x, double y, const std::string& s, const std::string& attrs) {
    out += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" " + attrs + ">" + xml_escape(s) + "</text>\n";
  }

  // The centre of a cell of the frame (row -1 and column cols() are the ring).
  Vec centre(Cell c) const {
    return {m_.grid_left() + (c.col + 1.5) * m_.cell, m_.grid_top() + (c.row + 1.5) * m_.cell};
  }

  void numbers() {
    const double cs = m_.cell;
    for (int k = 0; k <= m_.cols + 1; ++k) {
      const bool ring = k == 0 || k == m_.cols + 1;
      if (!m_.every_number && (ring || !(k == 1 || k % 5 == 0 || k == m_.cols))) continue;
      text(m_.grid_left() + (k + 0.5) * cs, m_.grid_top() - 4, std::to_string(k),
           std::string("font-size=\"") + num(m_.number_font) + "\" text-anchor=\"middle\" fill=\"" + (ring ? "#aaaaaa" : "#444444") + "\"");
    }
    for (int r = 0; r <= m_.rows + 1; ++r) {
      const bool ring = r == 0 || r == m_.rows + 1;
      if (!m_.every_number && (ring || !(r == 1 || r % 5 == 0 || r == m_.rows))) continue;
      text(m_.grid_left() - 4, m_.grid_top() + (r + 0.5) * cs + m_.number_font * 0.35, std::to_string(r),
           std::string("font-size=\"") + num(m_.number_font) + "\" text-anchor=\"end\" fill=\"" + (ring ? "#aaaaaa" : "#444444") + "\"");
    }
  }

  // The ring (light grey: outside the frame, robots may stand there), the frame with every cell
  // outlined by the grid lines, and enclosed empty cells (no robot reaches them) in a darker grey.
  void frame(const Grid& g) {
    const double cs = m_.cell, x0 = m_.grid_left(), y0 = m_.grid_top();
    out += "<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(m_.grid_width()) + "\" height=\"" +
           num(m_.grid_height()) + "\" fill=\"#f2f2f2\" stroke=\"#cccccc\" stroke-dasharray=\"3,3\"/>\n";
    const double fx = x0 + cs, fy = y0 + cs, fw = m_.cols * cs, fh = m_.rows * cs;
    out += "<rect x=\"" + num(fx) + "\" y=\"" + num(fy) + "\" width=\"" + num(fw) + "\" height=\"" + num(fh) + "\" fill=\"#ffffff\"/>\n";
    const auto reach = reachable_cells(g);
    for (int r = 0; r < g.rows(); ++r)
      for (int k = 0; k < g.cols(); ++k)
        if (!g.brick({r, k}) && !reach[static_cast<std::size_t>(r + 1)][static_cast<std::size_t>(k + 1)])
          out += "<rect class=\"hole\" x=\"" + num(fx + k * cs) + "\" y=\"" + num(fy + r * cs) + "\" width=\"" + num(cs) +
                 "\" height=\"" + num(cs) + "\" fill=\"#c8c8c8\"/>\n";
    // One path for all inner grid lines rather than a rect per empty cell: a 100 x 100 frame in
    // 2000 states stays a file of megabytes, not tens of them.
    std::string d;
    for (int k = 1; k < m_.cols; ++k) d += "M" + num(fx + k * cs) + " " + num(fy) + "v" + num(fh);
    for (int r = 1; r < m_.rows; ++r) d += "M" + num(fx) + " " + num(fy + r * cs) + "h" + num(fw);
    if (!d.empty()) out += "<path d=\"" + d + "\" fill=\"none\" stroke=\"#bbbbbb\" stroke-width=\"1\"/>\n";
    out += "<rect x=\"" + num(fx) + "\" y=\"" + num(fy) + "\" width=\"" + num(fw) + "\" height=\"" + num(fh) +
           "\" fill=\"none\" stroke=\"#555555\" stroke-width=\"1.5\"/>\n";
  }

  void bricks(const Grid& g) {
    const double cs = m_.cell, inset = cs >= 14 ? 1.5 : 0.5;
    for (int r = 0; r < g.rows(); ++r)
      for (int k = 0; k < g.cols(); ++k) {
        const auto colour = g.at({r, k});
        if (!colour) continue;
        const Vec c = centre({r, k});
        out += "<rect class=\"brick\" data-row=\"" + std::to_string(r + 1) + "\" data-col=\"" + std::to_string(k + 1) + "\" x=\"" +
               num(c.x - cs / 2 + inset) + "\" y=\"" + num(c.y - cs / 2 + inset) + "\" width=\"" + num(cs - 2 * inset) +
               "\" height=\"" + num(cs - 2 * inset) + "\" fill=\"" + fill_of(*colour) + "\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
        if (cs >= 14)
          text(c.x, c.y + cs * 0.16, std::string(colour_name(*colour)),
               std::string("font-size=\"") + num(cs * 0.42) + "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"" + letter_of(*colour) + "\"");
      }
  }

  // Where the robot stands at a site, in pixels, and the way it faces (a unit vector). FLUSH: on the
  // line between the two cells in front of the pair, facing the pair. CORNER: in the nook, facing
  // the corner brick diagonally.
  std::pair<Vec, Vec> stand(const Site& s) const {
    if (s.observation.kind == SiteKind::Flush) {
      const Vec p = centre(s.right_front), q = centre(s.left_front);
      return {{(p.x + q.x) / 2, (p.y + q.y) / 2}, unit(s.toward_right)};
    }
    const Vec l = unit(s.toward_left), r = unit(s.toward_right);
    return {centre(s.right_front), {(l.x + r.x) / std::sqrt(2.0), (l.y + r.y) / std::sqrt(2.0)}};
  }

  // An arrow where the robot stands, pointing the way it faces, and the site's number behind it.
  // Two sites can stand at one point: the two faces of a one-cell corridor between parallel pairs.
  // Their arrows point away from each other, and `shared` moves each number beside its own arrow,
  // where the other arrow is not. (Two nooks in one cell face different diagonals: no clash.)
  void site(const Grid& g, const Site& s, std::size_t number, bool shared) {
    const double cs = m_.cell;
    const auto [a, u] = stand(s);
    const Vec n{-u.y, u.x};
    const double from = shared ? 0.1 : 0.02, to = shared ? 0.46 : 0.42;
    const Vec tip{a.x + u.x * to * cs, a.y + u.y * to * cs};
    const Vec base{a.x + u.x * from * cs, a.y + u.y * from * cs};
    const double w = 0.2 * cs;
    out += "<g class=\"site\"><title>" + xml_escape(std::to_string(number) + "  " + s.observation.name() + "  " + site_description(g, s)) +
           "</title>\n";
    out += "<polygon points=\"" + num(tip.x) + "," + num(tip.y) + " " + num(base.x + n.x * w) + "," + num(base.y + n.y * w) + " " +
           num(base.x - n.x * w) + "," + num(base.y - n.y * w) + "\" fill=\"#a0007a\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>\n";
    if (cs >= 14) {
      const double f = std::max(8.0, cs * 0.36);
      const Vec at = shared ? Vec{a.x + (u.x * 0.26 + n.x * 0.42) * cs, a.y + (u.y * 0.26 + n.y * 0.42) * cs}
                            : Vec{a.x - u.x * 0.22 * cs, a.y - u.y * 0.22 * cs};
      text(at.x, at.y + f * 0.35, std::to_string(number), "font-size=\"" + num(f) + "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"#a0007a\"");
    }
    out += "</g>\n";
  }

private:
  const Metrics& m_;
};

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out += "\xEF\xBF\xBD";
        else out += ch;
    }
  }
  return out;
}

std::string show_svg(const Layout& layout) {
  const Metrics m = metrics(layout);
  const std::size_t count = layout.states.size();

  // Every panel gets the size of the largest, so that the grid of panels lines up.
  std::vector<std::vector<Site>> all_sites;
  std::vector<std::vector<std::string>> legends;
  std::vector<std::string> titles;
  double width = m.grid_left() + m.grid_width() + Metrics::pad;
  std::size_t most_lines = 1;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& st = layout.states[i];
    all_sites.push_back(sites(st.grid));
    legends.push_back(legend(layout, static_cast<int>(i), all_sites.back()));
    const std::string role = role_of(layout, static_cast<int>(i));
    titles.push_back(st.name + (role.empty() ? "" : " (" + role + ")"));
    width = std::max(width, 2 * Metrics::pad + static_cast<double>(length(titles.back())) * 8.2);
    for (const auto& l : legends.back()) width = std::max(width, 2 * Metrics::pad + static_cast<double>(length(l)) * Metrics::char_width);
    most_lines = std::max(most_lines, legends.back().size());
  }
  width = std::ceil(width);
  const double height = std::ceil(m.legend_top() + static_cast<double>(most_lines - 1) * Metrics::line + Metrics::pad);

  const double gap = 12, header = 58;
  const std::size_t per_row = std::clamp<std::size_t>(static_cast<std::size_t>((1280 - gap) / (width + gap)), 1, std::max<std::size_t>(count, 1));
  const std::size_t panel_rows = (count + per_row - 1) / per_row;
  const double total_w = std::max(680.0, gap + static_cast<double>(per_row) * (width + gap));
  const double total_h = header + static_cast<double>(panel_rows) * (height + gap) + (count == 0 ? gap : 0);

  Writer w(m);
  std::string& out = w.out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(total_w) + "\" height=\"" + num(total_h) + "\" viewBox=\"0 0 " +
         num(total_w) + " " + num(total_h) + "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  const std::string name = layout.name.empty() ? std::string("(unnamed layout)") : layout.name;
  const auto counted = [](std::size_t n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
  const std::string summary = name + ": " + counted(count, "state") + ", " + counted(layout.edges.size(), "edge");
  out += "<title>" + xml_escape(summary) + "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  w.text(gap, 22, summary, "font-size=\"16\" font-weight=\"bold\" fill=\"#000000\"");
  w.text(gap, 38, "Rows and columns numbered as --show prints them; the light grey ring (0 and the last) is just outside the frame.",
         "font-size=\"10.5\" fill=\"#444444\"");
  w.text(gap, 51, "Arrow k: where the robot stands at site k of the legend, pointing the way it faces. Dark grey: enclosed, unreachable.",
         "font-size=\"10.5\" fill=\"#444444\"");

  for (std::size_t i = 0; i < count; ++i) {
    const auto& st = layout.states[i];
    const double x = gap + static_cast<double>(i % per_row) * (width + gap);
    const double y = header + static_cast<double>(i / per_row) * (height + gap);
    out += "<g class=\"state\" transform=\"translate(" + num(x) + "," + num(y) + ")\">\n";
    out += "<title>" + xml_escape(titles[i]) + "</title>\n";
    out += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" rx=\"6\" fill=\"#ffffff\" stroke=\"#999999\" stroke-width=\"1\"/>\n";
    w.text(Metrics::pad, Metrics::pad + 13, titles[i], "font-size=\"14\" font-weight=\"bold\" fill=\"#000000\"");
    w.numbers();
    w.frame(st.grid);
    w.bricks(st.grid);
    const auto& ss = all_sites[i];
    std::map<std::pair<double, double>, int> standing;  // sites per point where a robot stands
    for (const auto& site : ss) {
      const Vec a = w.stand(site).first;
      ++standing[{a.x, a.y}];
    }
    for (std::size_t k = 0; k < ss.size(); ++k) {
      const Vec a = w.stand(ss[k]).first;
      w.site(st.grid, ss[k], k + 1, standing[{a.x, a.y}] > 1);
    }
    double ly = m.legend_top();
    for (const auto& l : legends[i]) {
      w.text(Metrics::pad, ly, l, "font-size=\"11\" font-family=\"DejaVu Sans Mono, Menlo, Consolas, monospace\" fill=\"#222222\" xml:space=\"preserve\"");
      ly += Metrics::line;
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace mrsc::construction
