// Shared by the subcommands: loading a model (warnings to stderr), the --robots override, the one rule
// for integer options, number text, the exit codes of --help and the JSON shape of an error.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/api/Json.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/model/SourceLoc.hpp"
#include "mrsc/model/Underflow.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrsc::cli {

// Reads and validates the model (at most max_bytes, --max-input-bytes) with the facade's load_model;
// prints its warnings to stderr unless quiet. Throws InputError.
// Then sets the --param values (set_parameter_values): a declared parameter, else a probability by
// name (O(S, x), a rule's text, act[K], ...), as sweep --param and the library take them.
LoadedModel load_model(const std::string& path, bool quiet = false, std::uint64_t max_bytes = kDefaultMaxInputBytes,
                       const std::vector<ParameterSetting>& params = {});

// The largest --robots (and `robots:` of a model file).
inline constexpr long long kMaxRobots = 1000000;

// Applies --robots N (N >= 1) over the file's `robots`.
void apply_robots(Model& model, std::optional<long long> robots);

// Every integer option follows one rule: digits, optionally with an exponent that keeps it a whole
// number ("100000", "1e6"); no sign, no decimal point. Out of range or malformed: InputError naming the
// option, the accepted range and the text as given.
std::uint64_t parse_integer(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max,
                            const std::string& expected);
// A finite real number (strtod syntax, no leading blank); InputError naming the option otherwise.
double parse_real(const std::string& option, const std::string& text, const std::string& expected);

// An integer option under that rule, checked while the command line is parsed (exit 2 when wrong).
CLI::Option* add_integer(CLI::App* cmd, const std::string& name, std::optional<long long>& value, long long min, long long max,
                         const std::string& help);
CLI::Option* add_integer(CLI::App* cmd, const std::string& name, long long& value, long long min, long long max,
                         const std::string& help);
CLI::Option* add_integer(CLI::App* cmd, const std::string& name, int& value, int min, int max, const std::string& help);

// The exit codes, as the footer of a command's --help (README, "Exit codes").
void add_exit_codes(CLI::App* cmd);
// A check for a real option in [low, high] whose message names the range as given ("a number from
// 1e-12 to 1, got '0'"), where CLI::Range printed it with six decimals ("0.000000 to 1.000000").
CLI::Validator real_range(double low, double high);

// {"error": {"code": 2, "file": ..., "line": ..., "column": ..., "message": ...}}: what --json prints
// on stdout instead of a result (file, line and column null when unknown).
std::string error_json(int code, const SourceLoc* loc, const std::string& message);

// One entry of --json's "files", what a command wrote (export, analyze --dot/--svg).
template <class Json>
Json written_file(const std::string& path, const std::string& kind, std::uint64_t bytes) {
  return Json{{"path", path}, {"kind", kind}, {"bytes", bytes}};
}

// Fixed-point text of a probability for tables ("0.250000").
std::string fixed(double x, int digits = 6);
// The InputError of an option's value: "OPTION must be EXPECTED, got 'TEXT'".
[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& text);
// A number in 12 significant digits ("%.12g"), the commands' text for values that are not table columns.
std::string number_text(double x);
// The stderr warning when doubles could not hold a probability (issue 12, item 4): the first one the
// model states (tiny), else the floating-point underflow flag of the computation. "warning: F:L:C:
// O(S0, <x>) = 1e-400 is below ...: <doing> in doubles, where it is 0 or loses digits, so <what> may
// be wrong; <exact> keeps it exactly".
void warn_underflow(const std::optional<TinyProbability>& tiny, const std::string& doing, const std::string& what,
                    const std::string& exact);
// "{x1, x2}": a set of observations by their names (check's and color's reports).
std::string obs_set_text(const Model& m, const std::vector<ObsId>& xs);
// An id (StateId, ObsId, a rule's index, all int) as an index into a vector.
inline std::size_t z(int i) { return static_cast<std::size_t>(i); }

}  // namespace mrsc::cli
