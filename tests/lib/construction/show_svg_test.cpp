// show_svg (lib/construction/ShowSvg.hpp): well-formed XML, one panel per state, one brick rect per
// brick at its cell, one arrow per site, and names escaped wherever they appear.
#include "TestLayouts.hpp"

#include "mrsc/construction/ShowSvg.hpp"

#include <catch2/catch.hpp>

#include <cctype>
#include <string>
#include <vector>

using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

// A small XML well-formedness check, enough for what show_svg writes: an optional <?xml?> prolog,
// one root element, every tag closed in order, attribute values quoted and free of '<', and '&'
// only as one of the five predefined entities. Returns "" or what is wrong and where.
std::string xml_problem(const std::string& s) {
  auto entity_ok = [&](std::size_t at) {
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
      if (s.compare(at, std::char_traits<char>::length(e), e) == 0) return true;
    return false;
  };
  auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; };
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  if (s.compare(0, 5, "<?xml") == 0) {
    i = s.find("?>");
    if (i == std::string::npos) return "unterminated prolog";
    i += 2;
  }
  while (i < s.size()) {
    if (s[i] == '&') {
      if (!entity_ok(i)) return "bare & at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s[i] == '>') return "bare > at " + std::to_string(i);  // legal XML, but show_svg escapes it
    if (s[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) return "text outside the root at " + std::to_string(i);
      ++i;
      continue;
    }
    const bool closing = i + 1 < s.size() && s[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < s.size() && name_char(s[j])) ++j;
    const std::string name = s.substr(name_start, j - name_start);
    if (name.empty()) return "tag without a name at " + std::to_string(i);
    if (closing) {
      if (j >= s.size() || s[j] != '>') return "bad closing tag at " + std::to_string(i);
      if (open.empty() || open.back() != name) return "</" + name + "> does not close " + (open.empty() ? std::string("anything") : open.back());
      open.pop_back();
      i = j + 1;
      continue;
    }
    // Attributes: name="value", separated by blanks.
    bool self_closing = false;
    for (;;) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) return "unterminated <" + name;
      if (s[j] == '>') break;
      if (s.compare(j, 2, "/>") == 0) {
        self_closing = true;
        ++j;
        break;
      }
      const std::size_t a = j;
      while (j < s.size() && name_char(s[j])) ++j;
      if (j == a || j + 1 >= s.size() || s[j] != '=' || s[j + 1] != '"') return "bad attribute in <" + name + " at " + std::to_string(a);
      j += 2;
      for (; j < s.size() && s[j] != '"'; ++j) {
        if (s[j] == '<') return "< in an attribute of <" + name;
        if (s[j] == '&' && !entity_ok(j)) return "bare & in an attribute of <" + name;
      }
      if (j >= s.size()) return "unterminated attribute of <" + name;
      ++j;
    }
    if (open.empty()) ++roots;
    if (!self_closing) open.push_back(name);
    i = j + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> is not closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// The text of each <g class="state"> panel, in document order.
std::vector<std::string> panels(const std::string& svg) {
  const std::string mark = "<g class=\"state\"";
  std::vector<std::string> out;
  for (std::size_t p = svg.find(mark); p != std::string::npos;) {
    const std::size_t next = svg.find(mark, p + mark.size());
    out.push_back(svg.substr(p, next == std::string::npos ? std::string::npos : next - p));
    p = next;
  }
  return out;
}

}  // namespace

TEST_CASE("the checker itself rejects what is not well-formed") {
  CHECK(xml_problem("<svg><g></g></svg>").empty());
  CHECK(xml_problem("<svg a=\"x &amp; y\"/>").empty());
  CHECK_FALSE(xml_problem("<svg><g></svg>").empty());
  CHECK_FALSE(xml_problem("<svg><text>a & b</text></svg>").empty());
  CHECK_FALSE(xml_problem("<svg><text>a <FLUSH B R> b</text></svg>").empty());
  CHECK_FALSE(xml_problem("<svg a=\"<\"/>").empty());
  CHECK_FALSE(xml_problem("<svg/><svg/>").empty());
}

TEST_CASE("show_svg draws every state of both tasks: one panel each, its bricks and its sites") {
  for (const char* file : {"task1.yaml", "task2.yaml"}) {
    INFO(file);
    const Layout l = read_layout_file(example_path(file));
    const std::string svg = show_svg(l);
    CHECK(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(xml_problem(svg).empty());
    const auto ps = panels(svg);
    REQUIRE(ps.size() == l.states.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const LayoutState& st = l.states[i];
      INFO(st.name);
      CHECK_THAT(ps[i], Catch::Contains("<title>" + st.name));
      CHECK(occurrences(ps[i], "class=\"brick\"") == static_cast<std::size_t>(st.grid.brick_count()));
      const auto ss = sites(st.grid);
      CHECK(occurrences(ps[i], "<g class=\"site\">") == ss.size());
      // The legend names every site, escaped.
      for (const auto& s : ss) CHECK_THAT(ps[i], Catch::Contains(xml_escape(s.observation.name())));
    }
    CHECK(occurrences(svg, "(start)</text>") == 1);
    CHECK(occurrences(svg, "(terminal)</text>") == l.terminals.size());
  }
}

TEST_CASE("show_svg puts each brick at its cell, numbered as --show numbers it") {
  const Layout l = read_layout_file(example_path("task1.yaml"));
  const auto ps = panels(show_svg(l));
  REQUIRE(ps.size() == l.states.size());
  // S2: G at row 1, column 2, north of R (row 2, column 2), B at row 2, column 3.
  const std::string& s2 = ps.at(1);
  CHECK_THAT(s2, Catch::Contains("data-row=\"1\" data-col=\"2\"") && Catch::Contains("data-row=\"2\" data-col=\"2\"") &&
                     Catch::Contains("data-row=\"2\" data-col=\"3\""));
  CHECK_THAT(s2, !Catch::Contains("data-row=\"1\" data-col=\"3\""));  // the nook S3 fills
  // Its sites, numbered in the order of show_text, with the tooltip saying where the robot stands.
  CHECK_THAT(s2, Catch::Contains("1  &lt;CORNER G B&gt;  in the nook at row 1, column 3, facing south-west"));
  CHECK_THAT(s2, Catch::Contains("\xE2\x86\x92 S3 by &lt;Y CORNER G B&gt;"));
}

TEST_CASE("show_svg escapes names: the layout's, and any state name a Layout in memory carries") {
  Layout l = read_layout_string("format: mrsc-construction/1\nname: \"Bricks <&> \\\"quoted\\\" 'too' \\x01\"\n"
                                "states:\n  A: |\n    R  B\n    .  .\n  B2: |\n    R  B\n    G  .\n"
                                "start: A\nterminal: B2\nedges:\n  - [A, B2, \"<G LEFT FLUSH B R>\"]\n");
  l.states[1].name = "x<&>y";
  const std::string svg = show_svg(l);
  CHECK(xml_problem(svg).empty());
  CHECK_THAT(svg, Catch::Contains("Bricks &lt;&amp;&gt; &quot;quoted&quot; &apos;too&apos; \xEF\xBF\xBD: 2 states, 1 edge"));
  CHECK_THAT(svg, Catch::Contains("x&lt;&amp;&gt;y (terminal)") && Catch::Contains("\xE2\x86\x92 x&lt;&amp;&gt;y by"));
  CHECK_THAT(svg, !Catch::Contains("<&>") && !Catch::Contains("\x01"));
  CHECK(panels(svg).size() == 2);
}

TEST_CASE("xml_escape") {
  CHECK(xml_escape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
  CHECK(xml_escape("tab\tnewline\n") == "tab\tnewline\n");
  CHECK(xml_escape(std::string("nul\0", 4)) == "nul\xEF\xBF\xBD");
  CHECK(xml_escape("R\xC3\xA9") == "R\xC3\xA9");  // UTF-8 passes through
}

TEST_CASE("show_svg of a large frame stays small enough and well-formed") {
  // 100 x 100 with a diagonal line of bricks: cells shrink, numbering thins out, grid lines are one path.
  Layout l;
  l.name = "big";
  Grid g(100, 100);
  for (int k = 0; k < 100; k += 2) g.set({k, k}, Colour::B);
  l.states.push_back({"S", g, {}});
  l.start = 0;
  const std::string svg = show_svg(l);
  CHECK(xml_problem(svg).empty());
  CHECK(occurrences(svg, "class=\"brick\"") == 50);
  CHECK(svg.size() < 400000);
}
