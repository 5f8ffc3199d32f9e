// The public facade of mrsc (mrsc/mrsc.hpp): load a model, then check, analyze or simulate it with
// the options of the command of that name; `mrsc` the command and the Python module both call these.
#pragma once

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Bounds.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
#include "mrsc/verifier/analysis/PropertyCheck.hpp"
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/Finding.hpp"
#include "mrsc/verifier/checks/Observability.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// Errors are the typed exceptions of mrsc/model/Errors.hpp: InputError (invalid input, with
// file:line:column in loc()), LimitError, AnalysisError, ResourceError, StoppedError.
namespace mrsc {

// ---- Models ------------------------------------------------------------------------------------

// A model as read, with what the reader warned about; `source` is the path as given (or the name of
// a model given as text), which the results' JSON calls "model".
struct LoadedModel {
  std::string source;
  Model model;
  std::vector<Diagnostic> warnings;
  // The declared parameters set_parameters set (--param NAME=VALUE): analyze refuses a NAME=LOW:HIGH
  // of one of them (the same name given twice on one command line), rather than prefer one silently.
  std::vector<std::string> parameters_set = {};
};

// An mrsc/1 model file (docs/model-format.md). Throws InputError (file:line:column).
LoadedModel load_model(const std::string& path, std::uint64_t max_input_bytes = kDefaultMaxInputBytes);
// The same from YAML text; `name` stands for the file in messages and in the results.
LoadedModel load_model_text(const std::string& yaml, const std::string& name = "<string>");

// A construction layout (mrsc-construction/1, docs/construction.md) turned into a model as
// `mrsc construction LAYOUT --controller FILE` does, with the layout's noise optionally overridden.
struct ConstructionOptions {
  std::string controller;  // a file holding only a `controller:` section; "" for none
  bool all_actions = false;
  bool noise_off = false;
  // Noise values by the layout's names (perceive, flush_as_corner, corner_as_flush, flush_success,
  // corner_success), as probability text ("0.115", "23/200").
  std::vector<std::pair<std::string, std::string>> noise;
};
LoadedModel load_construction(const std::string& layout_path, const ConstructionOptions& options = {},
                              std::uint64_t max_input_bytes = kDefaultMaxInputBytes);

// The largest number of robots (--robots and `robots:`).
inline constexpr long long kMaxRobots = 1000000;

// N robots instead of the file's `robots`; InputError unless 1 <= n <= kMaxRobots.
void set_robots(LoadedModel& model, long long n);

// The probabilities that can be changed by name (set_parameter):
//   NAME                       a parameter the file declares (`parameters:`): every expression over it
//                              is re-evaluated; it takes precedence over the names below;
//   "O(S, x)"                  the probability that task state S gives observation x (listed in S);
//   "Act(x, m, {c...}, a)"     an Act rule by its text without " = p", as `mrsc check` prints it;
//   "IState(m, x, m')", "Comm(x, c)"   the same for IState and Comm rules;
//   "act[K]", "istate[K]", "comm[K]"   the K-th rule of that list (1-based, as --explain numbers them).
std::vector<std::string> parameter_names(const LoadedModel& model);
// Sets one to `value` (a probability literal: "0.115", "23/200"), then validates the model again as
// the reader does (sums, ranges). Throws InputError naming the parameter.
void set_parameter(LoadedModel& model, const std::string& name, const std::string& value);
// The same with an exact value (sweep's grid points: no text, so 1e-400 stays short).
void set_parameter(LoadedModel& model, const std::string& name, const mpq_class& value);
// Sets declared parameters (--param NAME=VALUE), re-evaluates and re-validates; InputError naming an
// unknown name (with the declared ones) or a value outside the declared range.
void set_parameters(LoadedModel& model, const std::vector<ParameterSetting>& settings);
// Every command's --param NAME=VALUE: each setting as set_parameter takes it (declared parameters
// first, all at once; then probabilities by name), and the model validated once after all of them, so
// that two observations of one state can be moved together (each alone would break the sum).
// InputError for a name given twice, an unknown name, or a model the values leave invalid.
void set_parameter_values(LoadedModel& model, const std::vector<ParameterSetting>& settings);

// A model given to simulate/analyze must have a controller; throws InputError naming the file.
const Controller& require_controller(const Model& model);

// Parses the command-line properties ("<property 1>", ...) and those of a properties file (when `file`
// is not ""), and binds them to the model. Throws InputError (source:line:column) for the first wrong one.
std::vector<Property> load_properties(const Model& model, const std::vector<std::string>& texts, const std::string& file = "");

// ---- check -------------------------------------------------------------------------------------

struct CheckRequest {
  std::optional<long long> robots;
  std::uint64_t max_states = 10'000'000;
  bool no_chain = false;
  const StopCondition* stop = nullptr;
};

struct CheckReport {
  LoadedModel model;  // with the robots applied
  ObservabilityReport observability;
  std::optional<ControllerReport> controller;
  std::vector<Finding> findings;  // sorted by severity
  int errors = 0;                 // error-level findings: the command's exit code is 1 when > 0
  std::size_t rules = 0;
  std::string controller_class = "none";
};

CheckReport check(LoadedModel model, const CheckRequest& request = {});
std::string to_json(const CheckReport& report);  // `mrsc check --json`, as printed

// ---- analyze -----------------------------------------------------------------------------------

struct AnalyzeRequest {
  std::optional<long long> robots;
  std::string solver = "topological";  // solver::solver_kind_names()
  std::uint64_t max_states = 10'000'000;
  std::optional<long> horizon;
  bool explain = false;
  int paths = 5;
  bool no_lumping = false;
  std::vector<std::string> properties;  // --property, as by mrsc query
  bool picture = false;  // compute the numbers of the task DAG picture (explain's, without paths)
  // --parametric NAME...: also P(success) and P(failure) as rational functions of these parameters,
  // on a chain of at most parametric_max_states states (Parametric.hpp).
  std::vector<std::string> parametric;
  std::uint64_t parametric_max_states = kParametricMaxStates;
  // --threads: threads building the chain (BuildOptions::threads; 0 = every hardware thread) and
  // solving it (SolverOptions::threads: the forward and adjoint solves side by side unless 1). The
  // results do not depend on it.
  int threads = 1;
  const StopCondition* stop = nullptr;
  // --param NAME=LOW:HIGH (repeatable, parse_parameter_interval): also bound P(success), P(failure) and
  // E[rounds] over that box of the model's named parameters (verifier/analysis/Bounds.hpp), refined to
  // bound_gap (P(success), absolute) and rounds_gap (E[rounds], relative).
  std::vector<std::string> param_ranges;
  std::vector<ParameterInterval> param_intervals;  // more of the box, given exactly (sweep's cells)
  double bound_gap = 1e-3;
  double rounds_gap = 1e-2;
  bool refine_rounds = true;  // false: no second pass for E[rounds] (sweep's cells report P(success) only)
};


struct AnalyzeReport {
  LoadedModel model;  // with the robots applied
  AnalysisResult result;
  std::optional<Explanation> explanation;  // with explain or picture
  bool explain = false;                    // the explanation is part of the report (--explain)
  std::vector<Property> properties;
  std::optional<QueryResult> query;
  // With param_ranges: the bounds over the box, its parameters' names (one per box dimension).
  std::optional<BoxBoundsResult> bounds;
  std::vector<std::string> bound_names;
  std::optional<ParametricResult> parametric;  // with request.parametric
  // 1 when a property bound does not hold, else 0 (the command's exit code).
  int exit_code() const;
};

AnalyzeReport analyze(LoadedModel model, const AnalyzeRequest& request = {});
std::string to_json(const AnalyzeReport& report);  // `mrsc analyze --json` (without "files")
// The Graphviz text of the task DAG picture (analyze --dot); needs `picture` or `explain`.
std::string task_dot(const AnalyzeReport& report);

// ---- simulate ----------------------------------------------------------------------------------

// What the output of a Monte Carlo run needs of the model: a summary that a part file can carry, so
// that `mrsc merge` prints exactly what the single run prints.
struct ModelSummary {
  std::string path;                // as given on the command line
  std::string name;
  std::vector<std::string> states;  // by StateId
  std::vector<bool> terminal;       // by StateId
  std::vector<std::pair<std::string, std::string>> warnings;  // (location, message) of the reader's warnings
  std::optional<std::string> tiny_probability;                // TinyProbability::str() of the first one
  int state_count() const { return static_cast<int>(states.size()); }
};
ModelSummary summarize_model(const LoadedModel& model);

struct SimulateRequest {
  std::optional<long long> robots;
  mc::SimulationOptions options;  // trials, stop rule, seed, threads, ... and the stop condition
};

struct SimulateReport {
  ModelSummary model;
  mc::SimulationResult result;
  // 130 when interrupted by a signal, 3 by the time limit, else 0 (the command's exit code).
  int exit_code() const;
};

SimulateReport simulate(LoadedModel model, const SimulateRequest& request = {});
std::string to_json(const SimulateReport& report);  // `mrsc simulate --json`, as printed

}  // namespace mrsc
