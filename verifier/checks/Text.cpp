// The small text helpers of verifier/checks/Text.hpp.
// Kept apart so every check words its sets and lists the same way.
#include "mrsc/verifier/checks/Text.hpp"

namespace mrsc::checks_text {

std::string join(const std::vector<std::string>& items, const std::string& last_sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? last_sep : ", ";
    out += items[i];
  }
  return out;
}

std::string obs_set(const Model& model, const std::vector<ObsId>& xs) {
  std::string out = "{";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + model.obs_name(xs[i]);
  return out + "}";
}

static std::string state_list(const Model& model, const std::vector<StateId>& ss, std::size_t more, const std::string& last_sep) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < ss.size() && i < kMaxNamed; ++i) names.push_back(model.state_name(ss[i]));
  const std::size_t rest = (ss.size() > kMaxNamed ? ss.size() - kMaxNamed : 0) + more;
  if (rest > 0) names.push_back(std::to_string(rest) + " more state" + (rest == 1 ? "" : "s"));
  return join(names, last_sep);
}

std::string states_and(const Model& model, const std::vector<StateId>& ss, std::size_t more) { return state_list(model, ss, more, " and "); }
std::string states_or(const Model& model, const std::vector<StateId>& ss, std::size_t more) { return state_list(model, ss, more, " or "); }

std::string message_set(const Controller& c, const std::vector<MessageId>& ms) {
  std::string out = "{";
  for (std::size_t i = 0; i < ms.size(); ++i) out += (i ? ", " : "") + c.messages.name(ms[i]);
  return out + "}";
}

std::string istate_name(const Controller& c, IStateId m) { return m == kAnyIState ? std::string("*") : c.istates.name(m); }

}  // namespace mrsc::checks_text
