// Parses controller rules written in the dissertation's notation (Tables 5.1-5.4, 5.7):
// "IState(m0, <z>, m1) = 1", "Comm(<z>, c0)", "Act(<x>, *, {c0, c2}, <b>) = 0.5". Names stay text here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc {

// A name for an observation or action: "<...>" (whitespace runs inside collapse to one space) or a
// bare token. For internal states and messages only bare tokens are allowed. A bare token is
// non-empty and has no whitespace and none of , ( ) { } = < > * (`*` is the wildcard).
// Names longer than kMaxNameLength characters are refused (YAML cannot key a map by more than 1024).
enum class NameKind { ObservationOrAction, Bare };
inline constexpr std::size_t kMaxNameLength = 1000;
std::optional<std::string> normalize_name(std::string_view text, NameKind kind, std::string* why = nullptr);

struct RuleSyntaxError {
  std::size_t offset = 0;  // where parsing stopped, 0-based into the rule text
  std::string message;     // what was expected there
};

struct IStateRuleText {
  std::string in, on, to;  // in may be "*"
  std::optional<std::string> p;
};
struct CommRuleText {
  std::string on, send;
  std::optional<std::string> p;
};
struct ActRuleText {
  std::string on, in;  // in may be "*"
  std::vector<std::string> needs;
  std::string action;
  std::optional<std::string> p;
};

// Each returns nullopt and fills *error when the text is not a rule of that kind.
std::optional<IStateRuleText> parse_istate_rule(std::string_view text, RuleSyntaxError* error);
std::optional<CommRuleText> parse_comm_rule(std::string_view text, RuleSyntaxError* error);
std::optional<ActRuleText> parse_act_rule(std::string_view text, RuleSyntaxError* error);

}  // namespace mrsc
