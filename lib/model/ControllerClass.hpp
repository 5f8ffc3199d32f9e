// The controller taxonomy of Section 3.5: DAct/PAct x IS/NoIS x Comm/NoComm.
// classify() derives the class from the rules, as defined in docs/model-format.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mrsc {

struct Controller;

struct ControllerClass {
  bool probabilistic = false;   // PAct: some Act rule has 0 < p < 1 (Eq. 3.8); DAct otherwise (Eq. 3.7)
  bool internal_state = false;  // IS: some IState rule with p > 0
  bool communication = false;   // Comm: some Comm rule with p > 0, or some Act rule that needs a message

  std::string str() const;  // "DAct-IS-NoComm"
  static std::optional<ControllerClass> parse(std::string_view text);
  friend bool operator==(const ControllerClass&, const ControllerClass&) = default;
};

ControllerClass classify(const Controller& controller);

}  // namespace mrsc
