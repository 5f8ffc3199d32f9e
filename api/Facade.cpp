// The facade's loading, parameters and runs (api/Facade.hpp): what cli/*Command.cpp did between
// parsing the options and printing, moved here unchanged so that the command and the library agree.
#include "mrsc/api/Facade.hpp"

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/ModelFile.hpp"
#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/model/Underflow.hpp"
#include "mrsc/parse/ModelValidate.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/verifier/analysis/Property.hpp"
#include "mrsc/verifier/analysis/TaskDot.hpp"
#include "mrsc/verifier/checks/PopulationChecks.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace mrsc {
namespace {

std::string range_text(long long min, long long max) {
  return "an integer between " + std::to_string(min) + " and " + std::to_string(max);
}

// A rule's text without its " = p": the name of its probability.
std::string without_probability(const std::string& text) { return text.substr(0, text.rfind(" = ")); }

Probability parse_value(const std::string& name, const std::string& value) {
  std::string why;
  std::optional<Probability> p = Probability::parse(value, &why);
  if (!p) throw InputError("parameter " + name + ": '" + value + "' is not a probability (" + why + ")");
  if (p->exact() < 0 || p->exact() > 1) throw InputError("parameter " + name + ": " + value + " is not between 0 and 1");
  return *p;
}

// The K of "act[K]", or nullopt when `name` is not of the form "<list>[K]".
std::optional<std::size_t> indexed(const std::string& name, const std::string& list) {
  if (name.size() < list.size() + 3 || name.compare(0, list.size() + 1, list + "[") != 0 || name.back() != ']') return std::nullopt;
  const std::string digits = name.substr(list.size() + 1, name.size() - list.size() - 2);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(digits));
}

// Finds the rule of `rules` that `name` designates (by index or by text) and sets its probability.
template <class Rule>
bool set_rule(const Model& m, std::vector<Rule>& rules, const std::string& list, const std::string& name, const Probability& p) {
  if (auto k = indexed(name, list)) {
    if (*k < 1 || *k > rules.size())
      throw InputError("parameter " + name + ": the controller has " + std::to_string(rules.size()) + " " + list + " rules, " + list +
                       "[1] to " + list + "[" + std::to_string(rules.size()) + "] (K counts from 1, in file order)");
    rules[*k - 1].p = p;
    return true;
  }
  Rule* found = nullptr;
  for (auto& r : rules)
    if (without_probability(rule_text(m, r)) == name) {
      if (found) throw InputError("parameter " + name + ": several rules have this text; name one as " + list + "[K]");
      found = &r;
    }
  if (!found) return false;
  found->p = p;
  return true;
}

// "O(S, x)" split into S and x; the observation's name may itself hold ", " (construction sites do not).
std::optional<std::pair<std::string, std::string>> observation_name(const std::string& name) {
  if (name.size() < 6 || name.compare(0, 2, "O(") != 0 || name.back() != ')') return std::nullopt;
  const std::string inner = name.substr(2, name.size() - 3);
  const std::size_t comma = inner.find(", ");
  if (comma == std::string::npos) return std::nullopt;
  return std::make_pair(inner.substr(0, comma), inner.substr(comma + 2));
}

}  // namespace

LoadedModel load_model(const std::string& path, std::uint64_t max_input_bytes) {
  ReadResult r = read_model_file(path, max_input_bytes);
  return LoadedModel{path, std::move(r.model), std::move(r.warnings), {}};
}

LoadedModel load_model_text(const std::string& yaml, const std::string& name) {
  ReadResult r = read_model_string(yaml, name);
  return LoadedModel{name, std::move(r.model), std::move(r.warnings), {}};
}

LoadedModel load_construction(const std::string& layout_path, const ConstructionOptions& options, std::uint64_t max_input_bytes) {
  construction::Layout layout = construction::read_layout_file(layout_path, max_input_bytes);
  for (const auto& [name, value] : options.noise) {
    const mpq_class q = parse_value("noise." + name, value).exact();
    construction::Noise& n = layout.noise;
    if (name == "perceive") n.perceive = q;
    else if (name == "flush_as_corner") n.flush_as_corner = q;
    else if (name == "corner_as_flush") n.corner_as_flush = q;
    else if (name == "flush_success") n.flush_success = q;
    else if (name == "corner_success") n.corner_success = q;
    else
      throw InputError("noise." + name + ": unknown; the noise values are perceive, flush_as_corner, corner_as_flush, "
                       "flush_success, corner_success");
  }
  construction::BuildOptions build;
  build.all_actions = options.all_actions;
  build.noise_off = options.noise_off;
  std::optional<construction::ControllerText> controller;
  if (!options.controller.empty()) controller = construction::read_controller_file(options.controller, max_input_bytes);
  const std::string name = std::filesystem::path(layout_path).filename().string();
  const construction::ModelFile file = construction::model_file(layout, build, name, controller);
  LoadedModel m = load_model_text(file.text, layout_path);
  m.warnings = file.warnings;
  return m;
}

void set_robots(LoadedModel& model, long long n) {
  if (n < 1 || n > kMaxRobots) throw InputError("robots must be " + range_text(1, kMaxRobots) + ", got " + std::to_string(n));
  model.model.robots = static_cast<int>(n);
}

std::vector<std::string> parameter_names(const LoadedModel& lm) {
  const Model& m = lm.model;
  std::vector<std::string> out = mrsc::parameter_names(m);  // the declared parameters first
  for (StateId s = 0; s < m.state_count(); ++s)
    for (const auto& w : m.world.O.by_state[static_cast<std::size_t>(s)]) out.push_back("O(" + m.state_name(s) + ", " + m.obs_name(w.obs) + ")");
  if (m.controller) {
    for (const auto& r : m.controller->istate) out.push_back(without_probability(rule_text(m, r)));
    for (const auto& r : m.controller->comm) out.push_back(without_probability(rule_text(m, r)));
    for (const auto& r : m.controller->act) out.push_back(without_probability(rule_text(m, r)));
  }
  return out;
}

void set_parameters(LoadedModel& lm, const std::vector<ParameterSetting>& settings) {
  apply_parameter_settings(lm.model, settings);  // refuses a name given twice among `settings`
  for (const ParameterSetting& s : settings)
    if (std::find(lm.parameters_set.begin(), lm.parameters_set.end(), s.name) == lm.parameters_set.end()) lm.parameters_set.push_back(s.name);
}

namespace {

// An exact value for the probability named `name`: InputError unless it lies in [0, 1].
Probability named_value(const std::string& name, const mpq_class& value) {
  if (value < 0 || value > 1) throw InputError("parameter " + name + ": " + exact_text(value) + " is not between 0 and 1");
  return Probability(value);
}

// Sets the probability named `name` (not a declared parameter) to p, and validates the model again
// unless told not to (set_parameter_values validates once after several).
void set_named_probability(LoadedModel& lm, const std::string& name, const Probability& p, bool validate = true) {
  Model& m = lm.model;
  bool done = false;
  if (auto o = observation_name(name)) {
    const auto s = m.world.states.find(o->first);
    if (!s) throw InputError("parameter " + name + ": no task state " + o->first);
    const auto x = m.world.observations.find(o->second);
    for (auto& w : m.world.O.by_state[static_cast<std::size_t>(*s)])
      if (x && w.obs == *x) {
        w.p = p;
        done = true;
      }
    if (!done) throw InputError("parameter " + name + ": task state " + o->first + " lists no observation " + o->second);
  } else if (m.controller) {
    Controller& c = *m.controller;
    done = set_rule(m, c.istate, "istate", name, p) || set_rule(m, c.comm, "comm", name, p) || set_rule(m, c.act, "act", name, p);
  }
  if (!done) {
    std::string declared;
    for (const Parameter& q : m.parameters) declared += (declared.empty() ? "" : ", ") + q.name;
    throw InputError("parameter " + name + ": no such parameter or probability; " +
                     (declared.empty() ? std::string("the model declares no parameters; ") : "the model declares " + declared + "; ") +
                     "probabilities are named O(STATE, OBSERVATION), a rule's text without \" = p\", or act[K], istate[K], comm[K]");
  }
  if (!validate) return;
  std::vector<Diagnostic> warnings;
  validate_model(m, warnings);  // the sums and the rules, as when the file is read
  lm.warnings = std::move(warnings);
}

}  // namespace

void set_parameter(LoadedModel& lm, const std::string& name, const std::string& value) {
  if (find_parameter(lm.model, name)) {  // a declared parameter (docs/model-format.md, "Parameters") comes first
    set_parameters(lm, {parse_parameter_setting(name + "=" + value)});
    return;
  }
  set_named_probability(lm, name, parse_value(name, value));
}

void set_parameter(LoadedModel& lm, const std::string& name, const mpq_class& value) {
  if (find_parameter(lm.model, name)) {
    set_parameters(lm, {ParameterSetting{name, value}});
    return;
  }
  set_named_probability(lm, name, named_value(name, value));
}

void set_parameter_values(LoadedModel& lm, const std::vector<ParameterSetting>& settings) {
  std::vector<ParameterSetting> declared, named;
  for (const ParameterSetting& s : settings) (find_parameter(lm.model, s.name) ? declared : named).push_back(s);
  set_parameters(lm, declared);  // refuses a declared name given twice
  for (std::size_t i = 0; i < named.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (named[j].name == named[i].name)
        throw InputError("--param " + named[i].name + " is given twice (" + named[i].name + "=" + exact_text(named[j].value) + " and " +
                         named[i].name + "=" + exact_text(named[i].value) + "); give each parameter one value");
    set_named_probability(lm, named[i].name, named_value(named[i].name, named[i].value), false);
  }
  if (named.empty()) return;
  std::vector<Diagnostic> warnings;
  try {
    validate_model(lm.model, warnings);  // the sums and the rules, as when the file is read
  } catch (const InputError& e) {
    throw blamed_on_settings(e, named);  // at the file:line the values broke, as set_parameters says it
  }
  lm.warnings = std::move(warnings);
}

const Controller& require_controller(const Model& model) {
  if (!model.controller)
    throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller (add a `controller:` section, or use `mrsc synth`)");
  return *model.controller;
}

std::vector<Property> load_properties(const Model& model, const std::vector<std::string>& texts, const std::string& file) {
  std::vector<Property> out;
  for (std::size_t i = 0; i < texts.size(); ++i) out.push_back(parse_property(texts[i], "<property " + std::to_string(i + 1) + ">"));
  if (!file.empty())
    for (auto& p : read_properties_file(file)) out.push_back(std::move(p));
  if (out.empty()) throw InputError("no property to check: give one or more PROPERTY arguments or --properties FILE");
  for (auto& p : out) bind_property(p, model);
  return out;
}

// ---- check ---------------------------------------------------------------------------------------

CheckReport check(LoadedModel model, const CheckRequest& request) {
  CheckReport rep;
  if (request.robots) set_robots(model, *request.robots);
  const Model& m = model.model;
  if (m.controller) {
    rep.rules = m.controller->istate.size() + m.controller->comm.size() + m.controller->act.size();
    rep.controller_class = classify(*m.controller).str();
  }
  // The design checks (docs/checks.md): observability always, the controller checks when there is one.
  rep.observability = observability(m);
  rep.findings = check_observability(m, rep.observability);
  if (m.population)  // a population world's aliased targets (Section 5.2.3.1), with or without a controller
    for (auto& f : check_population(m))
      if (f.code == "aliased-targets") rep.findings.push_back(std::move(f));
  if (m.controller) {
    ControllerCheckOptions co;
    co.use_chain = !request.no_chain;
    co.max_states = request.max_states;
    co.stop = request.stop;
    rep.controller = check_controller(m, co);
    rep.findings.insert(rep.findings.end(), rep.controller->findings.begin(), rep.controller->findings.end());
  }
  sort_by_severity(rep.findings);
  rep.errors = count_severity(rep.findings, Severity::Error);
  rep.model = std::move(model);
  return rep;
}

// ---- analyze -------------------------------------------------------------------------------------

int AnalyzeReport::exit_code() const {
  if (query)
    for (const auto& v : query->values)
      if (v.verdict && !*v.verdict) return 1;
  return 0;
}

namespace {

// The bounds of --param NAME=LOW:HIGH: the names resolved, the box checked against the declared
// ranges and every expression's range over it against [0, 1], then branch and bound.
void bound_parameters(AnalyzeReport& rep, const LoadedModel& lm, const AnalyzeRequest& request, AnalysisOptions a) {
  const Model& m = lm.model;
  ParameterBox box;
  std::vector<int> ids;
  // The same name twice, or a name --param NAME=VALUE already set: refused, the last would win.
  require_parameters_once(request.param_ranges, lm.parameters_set);
  std::vector<std::pair<std::string, ParameterInterval>> intervals;  // the text messages quote, the interval
  for (const std::string& text : request.param_ranges) {
    const auto iv = parse_parameter_interval(text);
    if (!iv) throw InputError("--param '" + text + "': expected NAME=LOW:HIGH");
    intervals.emplace_back(text, *iv);
  }
  for (const ParameterInterval& iv : request.param_intervals)
    intervals.emplace_back(iv.name + "=" + exact_text(iv.low) + ":" + exact_text(iv.high), iv);
  for (const auto& [text, given] : intervals) {
    const ParameterInterval* iv = &given;
    struct {
      std::string name;
      double low, high;
    } r{iv->name, enclose(iv->low).lo, enclose(iv->high).hi};  // widened outward to doubles when an end is not one
    const auto id = find_parameter(m, r.name);
    if (!id) {
      std::string known;
      for (const std::string& n : parameter_names(m)) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--param " + r.name + ": " + m.file + " declares no parameter of that name (" +
                       (known.empty() ? "it has no parameters section" : "it declares " + known) + ")");
    }
    if (std::find(ids.begin(), ids.end(), *id) != ids.end()) throw InputError("--param " + r.name + " is given twice; give each parameter once");
    const Parameter& p = m.parameters[static_cast<std::size_t>(*id)];
    if (p.low && p.high && (iv->low < *p.low || iv->high > *p.high))
      throw InputError(p.loc, "--param " + text + ": outside the range [" + exact_text(*p.low) + ", " + exact_text(*p.high) +
                                  "] the model declares for " + r.name + " (the model is valid only there)");
    ids.push_back(*id);
    box.low.push_back(r.low);
    box.high.push_back(r.high);
    rep.bound_names.push_back(r.name);
  }
  // Every probability must stay a probability over the whole box (the enclosure may be a little wider).
  ParameterBox all;
  for (const mpq_class& v : current_point(m)) {
    const Interval x = enclose(v);
    all.named.push_back(ParamInterval{x.lo, x.hi});
  }
  for (std::size_t k = 0; k < ids.size(); ++k) all.named[static_cast<std::size_t>(ids[k])] = ParamInterval{box.low[k], box.high[k]};
  // A probability that breaks it is named as the NAME=VALUE check names it: where the file writes it.
  auto site_of = [&](const Probability& p) {
    if (auto s = probability_site(m, &p)) return *s;
    return ProbabilitySite{SourceLoc{m.file, 0, 0}, "the probability"};
  };
  for_each_probability(m, [&](const Probability& p) {
    if (!p.expression()) return;
    ParamInterval r{0, 1};
    try {
      r = p.expression()->range(all.named);
    } catch (const std::domain_error&) {
      const ProbabilitySite s = site_of(p);
      throw InputError(s.loc, "--param: " + s.what + " (written '" + p.expression()->text() + "') may divide by zero over the box");
    }
    if (r.low < -1e-12 || r.high > 1 + 1e-12) {
      const ProbabilitySite s = site_of(p);
      std::ostringstream o;
      o << "--param: over the box, " << s.what << " (written '" << p.expression()->text() << "') ranges over [" << r.low << ", "
        << r.high << "], outside [0, 1]; narrow the box";
      throw InputError(s.loc, o.str());
    }
  });
  // The inner analyses run whole; the search polls the time limit between its steps.
  a.solver.stop = nullptr;
  a.build.stop = nullptr;
  if (a.solver.kind == solver::SolverKind::Rational) a.solver.kind = solver::SolverKind::Topological;
  BoxBoundsOptions bo;
  bo.gap = request.bound_gap;
  bo.rounds_gap = request.rounds_gap;
  if (!request.refine_rounds) bo.max_rounds_boxes = 0;
  bo.stop = request.stop;
  rep.bounds = bound_over_box(named_box_problem(m, ids, a), box, bo);
}

}  // namespace

AnalyzeReport analyze(LoadedModel model, const AnalyzeRequest& request) {
  AnalyzeReport rep;
  if (request.robots) set_robots(model, *request.robots);
  const Model& m = model.model;
  require_controller(m);
  AnalysisOptions a;
  a.solver.kind = solver::parse_solver_kind(request.solver);
  a.solver.stop = request.stop;
  a.build.max_states = request.max_states;
  a.build.lump = !request.no_lumping;
  a.build.threads = request.threads;
  a.solver.threads = request.threads;  // the forward and adjoint solves side by side unless 1
  a.build.stop = request.stop;
  if (request.horizon) a.horizon = *request.horizon;
  if (!request.properties.empty()) rep.properties = load_properties(m, request.properties, "");  // bad ones stop before the analysis
  if (!request.parametric.empty()) {  // first: its chain limit is the smaller one
    ParametricOptions p;
    p.parameters = request.parametric;
    p.build = a.build;
    p.build.max_states = request.parametric_max_states;
    rep.parametric = parametric_analysis(m, p);
  }
  rep.result = analyze(m, a);
  if (!request.param_ranges.empty() || !request.param_intervals.empty()) bound_parameters(rep, model, request, a);
  if (!rep.properties.empty()) {
    QueryOptions q;
    q.solver = a.solver;
    q.build = a.build;
    rep.query = query(m, rep.properties, q);
  }
  rep.explain = request.explain;
  if (request.explain || request.picture) {  // the picture's failure, stuck and edge numbers are explain's
    ExplainOptions eo;
    eo.solver = a.solver;
    if (eo.solver.kind == solver::SolverKind::Rational) eo.solver.kind = solver::SolverKind::Topological;
    eo.build = a.build;
    eo.paths = request.explain ? request.paths : 0;
    rep.explanation = explain(m, eo);
  }
  rep.model = std::move(model);
  return rep;
}

std::string task_dot(const AnalyzeReport& report) {
  if (!report.explanation) throw InputError("the task DAG picture needs an analysis with `picture` or `explain`");
  return task_dot(report.model.model, report.result, *report.explanation);
}

// ---- simulate ------------------------------------------------------------------------------------

ModelSummary summarize_model(const LoadedModel& model) {
  ModelSummary s;
  s.path = model.source;
  s.name = model.model.name;
  for (StateId u = 0; u < model.model.state_count(); ++u) {
    s.states.push_back(model.model.state_name(u));
    s.terminal.push_back(model.model.task.is_terminal(u));
  }
  for (const auto& w : model.warnings) s.warnings.emplace_back(w.loc.str(), w.message);
  if (auto tiny = first_tiny_probability(model.model)) s.tiny_probability = tiny->str();
  return s;
}

int SimulateReport::exit_code() const {
  if (result.interrupted) return result.interrupted_by_signal ? 130 : 3;
  return 0;
}

SimulateReport simulate(LoadedModel model, const SimulateRequest& request) {
  if (request.robots) set_robots(model, *request.robots);
  require_controller(model.model);
  SimulateReport rep;
  rep.result = mc::simulate(model.model, request.options);
  rep.model = summarize_model(model);
  return rep;
}

}  // namespace mrsc
