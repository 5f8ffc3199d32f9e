// Names in the dissertation's notation for the checks' messages: "{<x>, <y>}", "S0, S1 and S2".
// Internal to verifier/checks; the CLI prints the finished messages.
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>
#include <vector>

namespace mrsc::checks_text {

std::string obs_set(const Model& model, const std::vector<ObsId>& xs);        // "{<x>, <z>}"
// "S0, S1 and S2". A long list names the first kMaxNamed states and counts the rest ("S0, ..., S9 and
// 3990 more states"), as does `more`, states left out before the call: messages stay a line or two.
inline constexpr std::size_t kMaxNamed = 10;
std::string states_and(const Model& model, const std::vector<StateId>& ss, std::size_t more = 0);
std::string states_or(const Model& model, const std::vector<StateId>& ss, std::size_t more = 0);  // "S0, S1 or S2"
std::string message_set(const Controller& c, const std::vector<MessageId>& ms);  // "{c0, c1}"
std::string istate_name(const Controller& c, IStateId m);                     // "m1", "*"
std::string join(const std::vector<std::string>& items, const std::string& last_sep);  // "a, b and c"

}  // namespace mrsc::checks_text
