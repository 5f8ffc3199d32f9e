// A small recursive-descent parser for rule text in the dissertation's notation (Section 3.4.3).
// It only checks syntax; the reader resolves names and checks probabilities and references.
#include "mrsc/parse/RuleText.hpp"

#include <cctype>

namespace mrsc {
namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_reserved(char c) {
  switch (c) {
    case ',': case '(': case ')': case '{': case '}': case '=': case '<': case '>': case '*':
      return true;
    default:
      return false;
  }
}

class Cursor {
public:
  explicit Cursor(std::string_view s) : s_(s) {}

  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= s_.size();
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool expect(char c, const char* what) {
    if (accept(c)) return true;
    return fail(std::string("expected ") + what);
  }
  bool keyword(std::string_view word) {
    skip_space();
    if (s_.substr(pos_, word.size()) != word) return fail("expected \"" + std::string(word) + "(\"");
    pos_ += word.size();
    return true;
  }
  // A name: <...> (if allowed), a bare token, or "*" (if allowed).
  bool name(std::string& out, bool angle_allowed, bool star_allowed, const char* what) {
    skip_space();
    std::size_t start = pos_;
    if (pos_ >= s_.size()) return fail(std::string("expected ") + what + ", found the end of the rule");
    if (s_[pos_] == '*') {
      if (!star_allowed) return fail(std::string("expected ") + what + " (\"*\" is not allowed here)");
      ++pos_;
      out = "*";
      return true;
    }
    if (s_[pos_] == '<') {
      if (!angle_allowed) return fail(std::string("expected ") + what + " (a bare name, not <...>)");
      std::size_t close = s_.find('>', pos_);
      std::size_t reopen = s_.find('<', pos_ + 1);
      if (close == std::string_view::npos || (reopen != std::string_view::npos && reopen < close))
        return fail("unterminated <...> name");
      auto n = normalize_name(s_.substr(start, close + 1 - start), NameKind::ObservationOrAction, &why_);
      if (!n) return fail(why_);
      out = *n;
      pos_ = close + 1;
      return true;
    }
    while (pos_ < s_.size() && !is_space(s_[pos_]) && !is_reserved(s_[pos_])) ++pos_;
    if (pos_ == start) return fail(std::string("expected ") + what);
    out = std::string(s_.substr(start, pos_ - start));
    return true;
  }
  // "= p" at the end, optional; p (the rest of the text) is kept for the reader to parse exactly.
  bool probability(std::optional<std::string>& out) {
    if (at_end()) return true;
    if (!accept('=')) return fail("expected \"= p\" or the end of the rule");
    skip_space();
    // The rest of the rule: a number or an expression over the model's parameters ("1 - misread").
    std::size_t start = pos_, end = s_.size();
    while (end > start && is_space(s_[end - 1])) --end;
    if (end == start) return fail("expected a probability after \"=\"");
    out = std::string(s_.substr(start, end - start));
    pos_ = s_.size();
    return true;
  }
  bool fail(std::string message) {
    if (!failed_) {
      failed_ = true;
      error_.offset = pos_;
      error_.message = std::move(message);
    }
    return false;
  }
  const RuleSyntaxError& error() const { return error_; }

private:
  std::string_view s_;
  std::size_t pos_ = 0;
  bool failed_ = false;
  RuleSyntaxError error_;
  std::string why_;
};

}  // namespace

std::optional<std::string> normalize_name(std::string_view text, NameKind kind, std::string* why) {
  auto fail = [&](std::string msg) -> std::optional<std::string> {
    if (why) *why = std::move(msg);
    return std::nullopt;
  };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  if (text.empty()) return fail("empty name");
  if (text.size() > kMaxNameLength)
    return fail("it is " + std::to_string(text.size()) + " characters long; a name may have at most " +
                std::to_string(kMaxNameLength));
  if (text.front() == '<') {
    if (kind == NameKind::Bare) return fail("a bare name was expected here, not <...>");
    if (text.size() < 2 || text.back() != '>') return fail("a name that starts with '<' must end with '>'");
    std::string out = "<";
    bool pending_space = false;
    for (char c : text.substr(1, text.size() - 2)) {
      if (c == '<' || c == '>') return fail("'<' and '>' cannot appear inside a <...> name");
      if (is_space(c)) {
        pending_space = out.size() > 1;
        continue;
      }
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in name");
      if (pending_space) out.push_back(' ');
      pending_space = false;
      out.push_back(c);
    }
    if (out.size() == 1) return fail("empty <> name");
    out.push_back('>');
    return out;
  }
  for (char c : text) {
    if (is_space(c)) return fail("a bare name cannot contain whitespace (write <...> for names with spaces)");
    if (is_reserved(c)) return fail(std::string("a bare name cannot contain '") + c + "'");
    if (static_cast<unsigned char>(c) < 0x20) return fail("control character in name");
  }
  return std::string(text);
}

std::optional<IStateRuleText> parse_istate_rule(std::string_view text, RuleSyntaxError* error) {
  Cursor c(text);
  IStateRuleText r;
  bool ok = c.keyword("IState") && c.expect('(', "\"(\" after IState") &&
            c.name(r.in, false, true, "an internal state or *") && c.expect(',', "\",\" after the internal state") &&
            c.name(r.on, true, false, "an observation") && c.expect(',', "\",\" after the observation") &&
            c.name(r.to, false, false, "the new internal state") && c.expect(')', "\")\"") && c.probability(r.p);
  if (!ok) {
    if (error) *error = c.error();
    return std::nullopt;
  }
  return r;
}

std::optional<CommRuleText> parse_comm_rule(std::string_view text, RuleSyntaxError* error) {
  Cursor c(text);
  CommRuleText r;
  bool ok = c.keyword("Comm") && c.expect('(', "\"(\" after Comm") && c.name(r.on, true, false, "an observation") &&
            c.expect(',', "\",\" after the observation") && c.name(r.send, false, false, "a message") &&
            c.expect(')', "\")\"") && c.probability(r.p);
  if (!ok) {
    if (error) *error = c.error();
    return std::nullopt;
  }
  return r;
}

std::optional<ActRuleText> parse_act_rule(std::string_view text, RuleSyntaxError* error) {
  Cursor c(text);
  ActRuleText r;
  bool ok = c.keyword("Act") && c.expect('(', "\"(\" after Act") && c.name(r.on, true, false, "an observation") &&
            c.expect(',', "\",\" after the observation") && c.name(r.in, false, true, "an internal state or *") &&
            c.expect(',', "\",\" after the internal state") && c.expect('{', "\"{\" (the required messages, {} for none)");
  if (ok && !c.accept('}')) {
    do {
      std::string m;
      ok = c.name(m, false, false, "a message");
      if (ok) r.needs.push_back(m);
    } while (ok && c.accept(','));
    ok = ok && c.expect('}', "\",\" or \"}\" in the message set");
  }
  ok = ok && c.expect(',', "\",\" after the message set") && c.name(r.action, true, false, "an action") &&
       c.expect(')', "\")\"") && c.probability(r.p);
  if (!ok) {
    if (error) *error = c.error();
    return std::nullopt;
  }
  return r;
}

}  // namespace mrsc
