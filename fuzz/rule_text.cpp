// Fuzz target: the rule-text parser (lib/parse/RuleText.hpp): IState/Comm/Act rules and normalize_name.
// A refusal (nullopt with a RuleSyntaxError) is expected; an exception, crash, or an error offset past the text is a finding.
#include "FuzzTarget.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/RuleText.hpp"

#include <string>
#include <string_view>

namespace {

template <class Parsed>
void check(const std::optional<Parsed>& parsed, const mrsc::RuleSyntaxError& error, std::string_view text, const char* what) {
  using mrsc::fuzz::FuzzFinding;
  if (parsed) return;
  if (error.offset > text.size()) throw FuzzFinding(std::string(what) + ": error offset past the end of the text");
  if (error.message.empty()) throw FuzzFinding(std::string(what) + ": a refusal without a message");
}

}  // namespace

int mrsc::fuzz::rule_text(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    RuleSyntaxError e1, e2, e3;
    check(parse_istate_rule(text, &e1), e1, text, "parse_istate_rule");
    check(parse_comm_rule(text, &e2), e2, text, "parse_comm_rule");
    check(parse_act_rule(text, &e3), e3, text, "parse_act_rule");
    for (NameKind kind : {NameKind::ObservationOrAction, NameKind::Bare}) {
      std::string why;
      auto name = normalize_name(text, kind, &why);
      if (name) {
        // A normal name is its own normal form.
        auto again = normalize_name(*name, kind);
        if (!again || *again != *name) throw FuzzFinding("normalize_name is not idempotent");
      } else if (why.empty()) {
        throw FuzzFinding("normalize_name refused a name without saying why");
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}

MRSC_FUZZ_ENTRY(rule_text)
