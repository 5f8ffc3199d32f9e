// --param NAME=VALUE and NAME=LOW:HIGH (see ParameterArgs.hpp). Values are read as the model file
// reads numbers (Probability::parse: decimals exactly, fractions p/q).
#include "mrsc/api/ParameterArgs.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Probability.hpp"

namespace mrsc {
namespace {

// NAME and the text after '='.
std::pair<std::string, std::string> split(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--param '" + text + "': expected NAME=VALUE, as misread_flush=0.115");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

mpq_class number(const std::string& text, const std::string& part, const std::string& whole) {
  std::string why;
  auto p = Probability::parse(part, &why);
  if (!p) throw InputError("--param '" + whole + "': '" + part + "' is not a number (" + why + ")");
  return p->exact();
}

}  // namespace

ParameterSetting parse_parameter_setting(const std::string& text) {
  auto [name, value] = split(text);
  if (value.find(':') != std::string::npos)
    throw InputError("--param '" + text + "': NAME=LOW:HIGH gives an interval; intervals are for analyze --param (bounds), "
                     "here give one value, NAME=VALUE");
  return ParameterSetting{name, number(value, value, text)};
}

std::optional<ParameterInterval> parse_parameter_interval(const std::string& text) {
  auto [name, value] = split(text);
  const auto colon = value.find(':');
  if (colon == std::string::npos) return std::nullopt;
  ParameterInterval out{name, number(value.substr(0, colon), value.substr(0, colon), text), number(value.substr(colon + 1), value.substr(colon + 1), text)};
  if (out.low > out.high) throw InputError("--param '" + text + "': the interval is empty (LOW > HIGH)");
  return out;
}

}  // namespace mrsc
