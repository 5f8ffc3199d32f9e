// Names of construction observations and actions, and their parsing (lib/construction/Vocabulary.hpp).
// Names are written with single spaces; parsing accepts any run of blanks between the words.
#include "mrsc/construction/Vocabulary.hpp"

#include <vector>

namespace mrsc::construction {
namespace {

// The words between '<' and '>', or nullopt (with *why) when the text is not bracketed.
std::optional<std::vector<std::string_view>> words(std::string_view text, std::string* why) {
  auto is_blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  if (text.size() < 2 || text.front() != '<' || text.back() != '>') {
    if (why) *why = "expected a name in angle brackets";
    return std::nullopt;
  }
  text = text.substr(1, text.size() - 2);
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_blank(text[i])) ++i;
    std::size_t j = i;
    while (j < text.size() && !is_blank(text[j])) ++j;
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

bool colour_word(std::string_view w, Colour& c, std::string* why) {
  auto parsed = parse_colour(w);
  if (!parsed) {
    if (why) *why = "unknown colour '" + std::string(w) + "' (the colours are R, G, B, Y, C, Bl)";
    return false;
  }
  c = *parsed;
  return true;
}

}  // namespace

std::string Observation::name() const {
  std::string s = kind == SiteKind::Flush ? "<FLUSH " : "<CORNER ";
  s += colour_name(right);
  s += ' ';
  s += colour_name(left);
  s += '>';
  return s;
}

std::optional<Observation> Observation::parse(std::string_view text, std::string* why) {
  auto w = words(text, why);
  if (!w) return std::nullopt;
  if (w->size() != 3 || ((*w)[0] != "FLUSH" && (*w)[0] != "CORNER")) {
    if (why) *why = "expected an observation <FLUSH X Y> or <CORNER X Y>";
    return std::nullopt;
  }
  Observation o;
  o.kind = (*w)[0] == "FLUSH" ? SiteKind::Flush : SiteKind::Corner;
  if (!colour_word((*w)[1], o.right, why) || !colour_word((*w)[2], o.left, why)) return std::nullopt;
  return o;
}

std::string Placement::name() const {
  std::string s = "<";
  s += colour_name(brick);
  switch (kind) {
    case PlacementKind::RightFlush: s += " RIGHT FLUSH "; break;
    case PlacementKind::LeftFlush: s += " LEFT FLUSH "; break;
    case PlacementKind::Corner: s += " CORNER "; break;
  }
  s += colour_name(right);
  s += ' ';
  s += colour_name(left);
  s += '>';
  return s;
}

std::optional<Placement> Placement::parse(std::string_view text, std::string* why) {
  auto w = words(text, why);
  if (!w) return std::nullopt;
  const auto& v = *w;
  Placement p;
  std::size_t colours_at = 0;
  if (v.size() == 5 && v[1] == "RIGHT" && v[2] == "FLUSH") {
    p.kind = PlacementKind::RightFlush;
    colours_at = 3;
  } else if (v.size() == 5 && v[1] == "LEFT" && v[2] == "FLUSH") {
    p.kind = PlacementKind::LeftFlush;
    colours_at = 3;
  } else if (v.size() == 4 && v[1] == "CORNER") {
    p.kind = PlacementKind::Corner;
    colours_at = 2;
  } else {
    if (why) *why = "expected a placement <Z RIGHT FLUSH X Y>, <Z LEFT FLUSH X Y> or <Z CORNER X Y>";
    return std::nullopt;
  }
  if (!colour_word(v[0], p.brick, why) || !colour_word(v[colours_at], p.right, why) ||
      !colour_word(v[colours_at + 1], p.left, why))
    return std::nullopt;
  return p;
}

}  // namespace mrsc::construction
