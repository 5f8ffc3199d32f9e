// Reading, printing and deriving the Section 3.5 controller class.
// The derivation is the single definition used by check, synth and the docs.
#include "model/ControllerClass.hpp"

#include "model/Model.hpp"

namespace mrsc {

std::string ControllerClass::str() const {
  std::string s = probabilistic ? "PAct" : "DAct";
  s += internal_state ? "-IS" : "-NoIS";
  s += communication ? "-Comm" : "-NoComm";
  return s;
}

std::optional<ControllerClass> ControllerClass::parse(std::string_view text) {
  ControllerClass c;
  std::string t(text);
  auto take = [&](std::string_view yes, std::string_view no, bool& flag) {
    if (t.rfind(yes, 0) == 0 && (t.size() == yes.size() || t[yes.size()] == '-')) {
      flag = true;
      t.erase(0, yes.size());
    } else if (t.rfind(no, 0) == 0 && (t.size() == no.size() || t[no.size()] == '-')) {
      flag = false;
      t.erase(0, no.size());
    } else {
      return false;
    }
    if (!t.empty() && t[0] == '-') t.erase(0, 1);
    return true;
  };
  if (!take("PAct", "DAct", c.probabilistic)) return std::nullopt;
  if (!take("IS", "NoIS", c.internal_state)) return std::nullopt;
  if (!take("Comm", "NoComm", c.communication)) return std::nullopt;
  if (!t.empty()) return std::nullopt;
  return c;
}

ControllerClass classify(const Controller& controller) {
  ControllerClass c;
  for (const auto& r : controller.act) {
    if (!r.p.is_zero() && !r.p.is_one()) c.probabilistic = true;
    if (!r.needs.empty()) c.communication = true;
  }
  for (const auto& r : controller.istate)
    if (!r.p.is_zero()) c.internal_state = true;
  for (const auto& r : controller.comm)
    if (!r.p.is_zero()) c.communication = true;
  return c;
}

}  // namespace mrsc
