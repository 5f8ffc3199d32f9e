// Strict yaml-cpp access (see YamlNodes.hpp): every malformed input ends in one InputError with
// file:line:column, never a yaml-cpp exception escaping or a silent conversion.
#include "mrsc/parse/YamlNodes.hpp"

#include "mrsc/model/Expression.hpp"
#include "mrsc/parse/RuleText.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>

namespace mrsc::yaml {

namespace {

// 1-based line and column (in characters) of a byte offset.
SourceLoc loc_of_offset(const std::string& text, std::size_t offset, const std::string& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column;  // continuation bytes belong to the character before
    }
  }
  return SourceLoc{file, line, column};
}

// The offset of the first byte that is not part of well-formed UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos. yaml-cpp would pass such bytes on into names, where the
// JSON output cannot hold them.
std::size_t invalid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else return i;
    if (i + static_cast<std::size_t>(len) > n) return i;
    if (s[i + 1] < lo || s[i + 1] > hi) return i;
    for (int k = 2; k < len; ++k)
      if ((s[i + static_cast<std::size_t>(k)] & 0xC0) != 0x80) return i;
    i += static_cast<std::size_t>(len);
  }
  return std::string::npos;
}

// yaml-cpp cannot read an implicit key longer than 1024 characters and reports a syntax error far from
// it ("end of map flow not found"). After such an error: the first scalar from the error's line on
// that is longer than kMaxNameLength, if any, so the message can say what is wrong.
std::optional<std::pair<std::size_t, std::size_t>> long_token_after(const std::string& text, std::size_t from) {
  std::size_t i = from;
  while (i > 0 && text[i - 1] != '\n') --i;  // from the start of the error's line
  const std::string stops = " \t\r\n,:{}[]#";
  while (i < text.size()) {
    std::size_t begin = i, end = i;
    if (text[i] == '"' || text[i] == '\'') {
      const char q = text[i];
      end = i + 1;
      while (end < text.size() && text[end] != q) end += (text[end] == '\\' && q == '"') ? 2 : 1;
      end = std::min(end + 1, text.size());
    } else if (stops.find(text[i]) == std::string::npos) {
      while (end < text.size() && stops.find(text[end]) == std::string::npos) ++end;
    } else {
      ++i;
      continue;
    }
    // The name's own length: quotes do not count.
    const std::size_t length = end - begin - ((text[begin] == '"' || text[begin] == '\'') ? std::min<std::size_t>(2, end - begin) : 0);
    if (length > kMaxNameLength) return std::make_pair(begin, length);
    i = end;
  }
  return std::nullopt;
}

// Counts the documents of a stream by yaml-cpp's events (no nodes built) and keeps where each starts.
class DocumentStarts : public YAML::EventHandler {
public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node load(const std::string& text, const std::string& file) {
  // yaml-cpp stops silently at a NUL byte; refuse such files instead of reading half of them.
  auto nul = text.find('\0');
  if (nul != std::string::npos)
    throw InputError(SourceLoc{file, loc_of_offset(text, nul, file).line, 1}, "the file contains a NUL byte (is it a text file?)");
  if (auto bad = invalid_utf8(text); bad != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[bad]));
    throw InputError(loc_of_offset(text, bad, file),
                     std::string("the file is not valid UTF-8: byte ") + byte + " does not start a well-formed character here");
  }
  // Not YAML::LoadAll: in yaml-cpp 0.7 it never returns on a stray ',' after the first document
  // ("  a: |\n ,", found by fuzz/layout_reader; jbeder/yaml-cpp#1040, fixed upstream by #1319), adding
  // one null document per turn until memory runs out. YAML::Load builds the first document only; a
  // second pass asks the parser for at most two documents' events.
  YAML::Node first;
  DocumentStarts starts;
  try {
    first = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(SourceLoc{file, e.mark.line + 1, e.mark.column + 1},
                     "YAML nesting reaches " + std::to_string(e.depth()) + " levels (the reader accepts at most " +
                         std::to_string(e.depth() - 1) + ", the top-level mapping counting as one)");
  } catch (const YAML::Exception& e) {
    const std::size_t pos = e.mark.pos >= 0 ? static_cast<std::size_t>(e.mark.pos) : 0;
    if (auto tok = long_token_after(text, pos))
      throw InputError(loc_of_offset(text, tok->first, file),
                       "a value of " + std::to_string(tok->second) + " characters: names may be at most " +
                           std::to_string(kMaxNameLength) + " characters long (and YAML keys at most 1024)");
    std::string msg = e.msg;
    if (msg.find("alias") != std::string::npos)
      msg += " (write the wildcard as \"*\" in quotes: a bare * starts a YAML alias)";
    int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    int col = e.mark.column >= 0 ? e.mark.column + 1 : 1;
    throw InputError(SourceLoc{file, line, col}, "YAML syntax: " + msg);
  }
  if (starts.starts.size() > 1) {
    // The second document starts at its "---" line; its node's mark is the fallback.
    SourceLoc at{file, 1, 1};
    std::size_t line_start = 0, seen = 0;
    bool found = false;
    bool content = false;  // a document before the first marker counts as the first one
    for (std::size_t i = 0; i <= text.size() && !found; ++i) {
      if (i == text.size() || text[i] == '\n') {
        const std::string line = text.substr(line_start, i - line_start);
        if (line.rfind("---", 0) == 0 && (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])))) {
          if (content || seen > 0) {
            at = loc_of_offset(text, line_start, file);
            found = true;
          }
          ++seen;
        } else if (!line.empty() && line[0] != '#' && line.find_first_not_of(" \t\r") != std::string::npos) {
          content = true;
        }
        line_start = i + 1;
      }
    }
    const YAML::Mark& second = starts.starts[1];
    if (found) throw InputError(at, "a second YAML document ('---'): a model file holds exactly one document");
    // No "---": yaml-cpp stopped the first document at text it could not read (a stray ',' ...).
    if (second.line >= 0) at = SourceLoc{file, second.line + 1, second.column + 1};
    throw InputError(at, "YAML syntax: unexpected text after the end of the document (a model file holds exactly one document)");
  }
  return first;
}

SourceLoc Context::loc(const YAML::Node& n) const {
  auto m = n.Mark();
  if (m.line < 0) return SourceLoc{file_, 0, 0};
  return SourceLoc{file_, m.line + 1, m.column + 1};
}

void Context::fail(const YAML::Node& at, const std::string& message) const { throw InputError(loc(at), message); }

std::vector<std::pair<YAML::Node, YAML::Node>> Context::entries(const YAML::Node& map, const std::string& what,
                                                                std::initializer_list<std::string_view> allowed) const {
  if (!map.IsMap()) fail(map, what + " must be a mapping (key: value)");
  std::vector<std::pair<YAML::Node, YAML::Node>> out;
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    // Copies, not references: yaml-cpp's iterator returns its pair through a temporary proxy.
    YAML::Node key = it->first;
    YAML::Node value = it->second;
    if (!key.IsScalar()) fail(key, "a key of " + what + " must be a plain name");
    const std::string& k = key.Scalar();
    if (!seen.insert(k).second) fail(key, "duplicate key '" + k + "' in " + what);
    if (allowed.size() > 0 && std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(key, "unknown key '" + k + "' in " + what + " (expected one of: " + list + ")");
    }
    out.emplace_back(key, value);
  }
  return out;
}

YAML::Node Context::required(const YAML::Node& map, const std::string& key, const std::string& what) const {
  YAML::Node v = map[key];
  if (!v) fail(map, what + " is missing the required key '" + key + "'");
  return v;
}

std::string Context::scalar(const YAML::Node& n, const std::string& what) const {
  if (n.IsNull() || !n.IsDefined()) fail(n, what + " is empty; expected a value");
  if (!n.IsScalar()) fail(n, what + " must be a single value, not a " + (n.IsMap() ? "mapping" : "list"));
  return n.Scalar();
}

std::vector<YAML::Node> Context::items(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence()) fail(n, what + " must be a list");
  std::vector<YAML::Node> out;
  for (const auto& item : n) out.push_back(item);
  return out;
}

std::optional<Probability> Context::parse_probability(const std::string& text, std::string* why) const {
  std::string literal_why;
  if (auto p = Probability::parse(text, &literal_why)) return p;
  std::string expr_why;
  auto e = Expression::parse(text, parameter_names_, &expr_why);
  if (!e) {
    // Without declared parameters the text was meant as a number: say why it is not one, and what an
    // expression would need.
    // Unless the text broke an expression's own limits (nesting, length): that is what to report then.
    const bool structural = expr_why.find("nested too deeply") != std::string::npos || expr_why.find("is longer than") != std::string::npos;
    if (why)
      *why = parameter_names_.empty() && !structural && expr_why.find("is not a declared parameter") == std::string::npos ? literal_why
                                                                                                                        : expr_why;
    return std::nullopt;
  }
  mpq_class value;
  try {
    value = e->evaluate(parameter_values_);
  } catch (const std::domain_error&) {
    if (why) *why = "it divides by zero at the parameters' values";
    return std::nullopt;
  }
  return Probability::from_expression(std::make_shared<const Expression>(std::move(*e)), value);
}

std::string Context::shown(const std::string& text, const Probability& p) {
  return p.expression() ? text + " = " + p.text() : text;
}

Probability Context::probability(const YAML::Node& n, const std::string& what) const {
  std::string text = scalar(n, what);
  std::string why;
  auto p = parse_probability(text, &why);
  // A long text is shown by its start and its length: the reason (a limit, a column) says the rest.
  const std::string echoed = text.size() <= 120 ? text : text.substr(0, 100) + "...' (" + std::to_string(text.size()) + " characters in all";
  if (!p) fail(n, what + " must be a probability (a number in [0, 1] such as 0.25 or 1/6, or an expression over the declared parameters), got '" + echoed + (text.size() <= 120 ? "'" : ")") + ": " + why);
  if (sgn(p->exact()) < 0 || p->exact() > 1)
    fail(n, what + " must be a probability in [0, 1], got " + shown(text, *p));
  return *p;
}

long long Context::integer(const YAML::Node& n, const std::string& what, long long lo, long long hi) const {
  std::string text = scalar(n, what);
  bool digits = !text.empty() && text.size() <= 18;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(text[i])) || (i == 0 && text[i] == '-' && text.size() > 1)))
      digits = false;
  if (!digits) fail(n, what + " must be a whole number, got '" + text + "'");
  long long v = std::stoll(text);
  if (v < lo || v > hi)
    fail(n, what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + text);
  return v;
}

}  // namespace mrsc::yaml
