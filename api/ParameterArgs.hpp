// The text forms of --param: NAME=VALUE (a value for a declared parameter, every command) and
// NAME=LOW:HIGH (an interval, for the bounds of analyze). Parsed exactly; InputError naming the text.
#pragma once

#include "mrsc/parse/ParameterValidate.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>

namespace mrsc {

struct ParameterInterval {
  std::string name;
  mpq_class low, high;  // low <= high
};

// "misread=0.2" or "misread=1/5". A text of the form NAME=LOW:HIGH is refused ("intervals are for
// analyze --param (bounds)"); anything else malformed too.
ParameterSetting parse_parameter_setting(const std::string& text);

// "misread=0.1:0.3" -> {misread, 1/10, 3/10}; nullopt when the text has no ':' (then it may be a
// NAME=VALUE setting); InputError when it is malformed or LOW > HIGH.
std::optional<ParameterInterval> parse_parameter_interval(const std::string& text);

}  // namespace mrsc
