// Reading, printing and deriving the Section 3.5 controller class.
// The derivation is the single definition used by check, synth and the docs.
#include "mrsc/model/ControllerClass.hpp"

#include "mrsc/model/Model.hpp"

namespace mrsc {

std::string ControllerClass::str() const {
  std::string s = probabilistic ? "PAct" : "DAct";
  s += internal_state ? "-IS" : "-NoIS";
  s += communication ? "-Comm" : "-NoComm";
  return s;
}

std::optional<ControllerClass> ControllerClass::parse(std::string_view text) {
  // Exactly three parts separated by '-': DAct|PAct, IS|NoIS, Comm|NoComm.
  std::string_view part[3];
  for (int i = 0; i < 3; ++i) {
    auto dash = text.find('-');
    if (i < 2 && dash == std::string_view::npos) return std::nullopt;
    part[i] = i < 2 ? text.substr(0, dash) : text;
    if (i < 2) text.remove_prefix(dash + 1);
  }
  ControllerClass c;
  if (part[0] == "PAct") c.probabilistic = true;
  else if (part[0] != "DAct") return std::nullopt;
  if (part[1] == "IS") c.internal_state = true;
  else if (part[1] != "NoIS") return std::nullopt;
  if (part[2] == "Comm") c.communication = true;
  else if (part[2] != "NoComm") return std::nullopt;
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
