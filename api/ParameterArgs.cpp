// --param NAME=VALUE and NAME=LOW:HIGH (see ParameterArgs.hpp). Values are read as the model file
// reads numbers (Probability::parse: decimals exactly, fractions p/q).
#include "mrsc/api/ParameterArgs.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Probability.hpp"

#include <limits>

namespace mrsc {
namespace {

// NAME and the text after '='.
std::pair<std::string, std::string> split(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--param '" + text + "': expected NAME=VALUE, as misread_flush=0.115");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

mpq_class number(const std::string& part, const std::string& whole) {
  std::string why;
  auto p = Probability::parse(part, &why);
  if (!p) throw InputError("--param '" + whole + "': '" + part + "' is not a number (" + why + ")");
  return p->exact();
}

}  // namespace

std::optional<std::uint64_t> parse_whole_number(const std::string& text) {
  std::size_t i = 0;
  std::uint64_t value = 0;
  bool overflow = false;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
    const std::uint64_t digit = static_cast<std::uint64_t>(text[i] - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) overflow = true;
    value = value * 10 + digit;
    ++i;
  }
  if (i == 0) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    int exponent = 0;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9' && exponent < 100) exponent = exponent * 10 + (text[j++] - '0');
    if (j == i + 1 || j != text.size()) return std::nullopt;
    for (int e = 0; e < exponent && value != 0; ++e) {
      if (value > std::numeric_limits<std::uint64_t>::max() / 10) overflow = true;
      value *= 10;
    }
    i = j;
  }
  if (i != text.size() || overflow) return std::nullopt;
  return value;
}

void require_parameters_once(const std::vector<std::string>& texts, const std::vector<std::string>& set) {
  // A text with no NAME= is left to the parser of its form, whose message says what is expected.
  auto name_of = [](const std::string& text) {
    const auto eq = text.find('=');
    return eq == std::string::npos ? std::string() : text.substr(0, eq);
  };
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string name = name_of(texts[i]);
    if (name.empty()) continue;
    for (const std::string& s : set)
      if (s == name)
        throw InputError("--param " + name + " is given twice (as NAME=VALUE and as " + texts[i] + "); give each parameter once");
    for (std::size_t j = 0; j < i; ++j)
      if (name_of(texts[j]) == name)
        throw InputError("--param " + name + " is given twice (" + texts[j] + " and " + texts[i] + "); give each parameter once");
  }
}

ParameterSetting parse_parameter_setting(const std::string& text) {
  auto [name, value] = split(text);
  if (value.find(':') != std::string::npos)
    throw InputError("--param '" + text + "': NAME=LOW:HIGH gives an interval; intervals are for analyze --param (bounds), "
                     "here give one value, NAME=VALUE");
  return ParameterSetting{name, number(value, text)};
}

std::optional<ParameterInterval> parse_parameter_interval(const std::string& text) {
  auto [name, value] = split(text);
  const auto colon = value.find(':');
  if (colon == std::string::npos) return std::nullopt;
  ParameterInterval out{name, number(value.substr(0, colon), text), number(value.substr(colon + 1), text)};
  if (out.low > out.high) throw InputError("--param '" + text + "': the interval is empty (LOW > HIGH)");
  return out;
}

}  // namespace mrsc
