// Strict yaml-cpp access (see YamlNodes.hpp): every malformed input ends in one InputError with
// file:line:column, never a yaml-cpp exception escaping or a silent conversion.
#include "parse/YamlNodes.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <set>

namespace mrsc::yaml {

YAML::Node load(const std::string& text, const std::string& file) {
  // yaml-cpp stops silently at a NUL byte; refuse such files instead of reading half of them.
  auto nul = text.find('\0');
  if (nul != std::string::npos) {
    int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n'));
    throw InputError(SourceLoc{file, line, 1}, "the file contains a NUL byte (is it a text file?)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(SourceLoc{file, e.mark.line + 1, e.mark.column + 1},
                     "YAML nesting is deeper than " + std::to_string(e.depth()) + " levels");
  } catch (const YAML::Exception& e) {
    std::string msg = e.msg;
    if (msg.find("alias") != std::string::npos)
      msg += " (write the wildcard as \"*\" in quotes: a bare * starts a YAML alias)";
    int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    int col = e.mark.column >= 0 ? e.mark.column + 1 : 1;
    throw InputError(SourceLoc{file, line, col}, "YAML syntax: " + msg);
  }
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

Probability Context::probability(const YAML::Node& n, const std::string& what) const {
  std::string text = scalar(n, what);
  std::string why;
  auto p = Probability::parse(text, &why);
  if (!p) fail(n, what + " must be a probability (a number in [0, 1] such as 0.25 or 1/6), got '" + text + "': " + why);
  if (sgn(p->exact()) < 0 || p->exact() > 1)
    fail(n, what + " must be a probability in [0, 1], got " + text);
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
