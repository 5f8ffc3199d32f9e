// The text forms of --param: NAME=VALUE (a value for a declared parameter, every command) and
// NAME=LOW:HIGH (an interval, for the bounds of analyze). Parsed exactly; InputError naming the text.
#pragma once

#include "mrsc/parse/ParameterValidate.hpp"

#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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

// The one rule of every integer option (--robots, --trials, sweep's STEPS; cli/Output.hpp's
// parse_integer): digits, optionally with an exponent that keeps it whole ("100000", "1e6"); no sign,
// no decimal point. nullopt when malformed or above 2^64 - 1.
std::optional<std::uint64_t> parse_whole_number(const std::string& text);

// Refuses (InputError, naming it and both texts) a parameter that two of `texts` name, in any mix
// of NAME=VALUE, NAME=LOW:HIGH and NAME=FROM:TO:STEPS, or that one of them names and `set` (the
// names already set to a value) holds: otherwise the last would silently win.
void require_parameters_once(const std::vector<std::string>& texts, const std::vector<std::string>& set = {});

}  // namespace mrsc
