// Implementation of the helpers every subcommand shares (cli/Output.hpp).
// Integer options are read as text so that "1e3" and an out-of-range value get the same treatment.
#include "Output.hpp"

#include "mrsc/model/Errors.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>

namespace mrsc::cli {
namespace {

std::string range_text(long long min, long long max) {
  return "an integer between " + std::to_string(min) + " and " + std::to_string(max);
}

}  // namespace

LoadedModel load_model(const std::string& path, bool quiet, std::uint64_t max_bytes, const std::vector<ParameterSetting>& params) {
  LoadedModel r = mrsc::load_model(path, max_bytes);
  // One rule for --param NAME=VALUE in every command, the library's (set_parameter): a declared
  // parameter comes first, else NAME is a probability by name; validated once after all of them.
  set_parameter_values(r, params);
  if (!quiet)
    for (const auto& w : r.warnings) std::cerr << w.str() << "\n";
  return r;
}

void apply_robots(Model& model, std::optional<long long> robots) {
  if (!robots) return;
  if (*robots < 1 || *robots > kMaxRobots)
    throw InputError("--robots must be " + range_text(1, kMaxRobots) + ", got " + std::to_string(*robots));
  model.robots = static_cast<int>(*robots);
}

std::uint64_t parse_integer(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max,
                            const std::string& expected) {
  const auto value = parse_whole_number(text);  // the rule is api/ParameterArgs.hpp's, shared with sweep's STEPS
  if (!value || *value < min || *value > max) bad_option(option, expected, text);
  return *value;
}

double parse_real(const std::string& option, const std::string& text, const std::string& expected) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) bad_option(option, expected, text);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) bad_option(option, expected, text);
  return v;
}

namespace {

// The three forms below differ only in where the checked value goes.
template <class Store>
CLI::Option* integer_option(CLI::App* cmd, const std::string& name, long long min, long long max, const std::string& help, Store store) {
  return cmd
      ->add_option_function<std::string>(
          name,
          [store, name, min, max](const std::string& text) {
            store(static_cast<long long>(parse_integer(name, text, static_cast<std::uint64_t>(min), static_cast<std::uint64_t>(max),
                                                       range_text(min, max))));
          },
          help)
      ->type_name("INT");
}

}  // namespace

CLI::Option* add_integer(CLI::App* cmd, const std::string& name, std::optional<long long>& value, long long min, long long max,
                         const std::string& help) {
  return integer_option(cmd, name, min, max, help, [&value](long long v) { value = v; });
}

CLI::Option* add_integer(CLI::App* cmd, const std::string& name, long long& value, long long min, long long max,
                         const std::string& help) {
  return integer_option(cmd, name, min, max, help + " (default " + std::to_string(value) + ")", [&value](long long v) { value = v; });
}

CLI::Option* add_integer(CLI::App* cmd, const std::string& name, int& value, int min, int max, const std::string& help) {
  return integer_option(cmd, name, min, max, help + " (default " + std::to_string(value) + ")",
                        [&value](long long v) { value = static_cast<int>(v); });
}

CLI::Validator real_range(double low, double high) {
  const std::string range = "a number from " + number_text(low) + " to " + number_text(high);
  return CLI::Validator(
      [low, high, range](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(v >= low && v <= high)) return "must be " + range + ", got '" + text + "'";
        return std::string();
      },
      "[" + number_text(low) + ", " + number_text(high) + "]");
}

void add_exit_codes(CLI::App* cmd) {
  cmd->footer(
      "Exit codes: 0 success; 1 a finding (an error-level check, a crosscheck disagreement, a property bound that does not hold); 2 invalid input "
      "(file:line:column and what was expected); 3 could not complete (a guard such as --max-states or "
      "--time-limit, memory, threads, disk); 130 interrupted (SIGINT/SIGTERM); 4 an internal error (a bug in mrsc, "
      "to be reported). With --json an error is "
      "{\"error\": {\"code\", \"file\", \"line\", \"column\", \"message\"}} on stdout. Integer options take "
      "digits, optionally with an exponent: 100000 or 1e5.\n");
}

std::string error_json(int code, const SourceLoc* loc, const std::string& message) {
  nlohmann::ordered_json e;
  e["code"] = code;
  const bool known = loc && !loc->file.empty();
  e["file"] = known ? nlohmann::ordered_json(loc->file) : nlohmann::ordered_json(nullptr);
  e["line"] = loc && loc->known() ? nlohmann::ordered_json(loc->line) : nlohmann::ordered_json(nullptr);
  e["column"] = loc && loc->known() ? nlohmann::ordered_json(loc->column) : nlohmann::ordered_json(nullptr);
  e["message"] = message;
  nlohmann::ordered_json j;
  j["error"] = e;
  return json_text(j);
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

void bad_option(const std::string& option, const std::string& expected, const std::string& text) {
  throw InputError(option + " must be " + expected + ", got '" + text + "'");
}

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

void warn_underflow(const std::optional<TinyProbability>& tiny, const std::string& doing, const std::string& what,
                    const std::string& exact) {
  if (tiny)
    std::cerr << "warning: " << tiny->str() << ": " << doing << " in doubles, where it is 0 or loses digits, so " << what
              << " may be wrong; " << exact << " keeps it exactly\n";
  else
    std::cerr << "warning: some probabilities fell below 2e-308 (floating-point underflow) while " << doing
              << " in doubles: values that small are 0 or lose digits, so " << what << " may be wrong; " << exact
              << " keeps them exactly\n";
}

std::string obs_set_text(const Model& m, const std::vector<ObsId>& xs) {
  std::string out = "{";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + m.obs_name(xs[i]);
  return out + "}";
}

}  // namespace mrsc::cli
