// The --json objects of check, analyze and simulate (api/Json.hpp), moved out of cli/*Command.cpp:
// the command prints them and the Python module returns them as dicts, so both have one shape.
#include "mrsc/api/Json.hpp"

#include "mrsc/parse/ModelWriter.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrsc {
namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

nlohmann::json names_of(const Model& m, const std::vector<ObsId>& xs) {
  nlohmann::json a = nlohmann::json::array();
  for (ObsId x : xs) a.push_back(m.obs_name(x));
  return a;
}

nlohmann::json finding_json(const Model& m, const Finding& f) {
  nlohmann::json j;
  j["severity"] = std::string(severity_name(f.severity));
  j["code"] = f.code;
  j["message"] = f.message;
  j["location"] = f.loc.known() ? nlohmann::json(f.loc.str()) : nlohmann::json(nullptr);
  nlohmann::json states = nlohmann::json::array(), actions = nlohmann::json::array(), istates = nlohmann::json::array(),
                 messages = nlohmann::json::array(), witness = nlohmann::json::array();
  nlohmann::json related = nlohmann::json::array();
  for (StateId s : f.states) states.push_back(m.state_name(s));
  for (StateId s : f.related_states) related.push_back(m.state_name(s));
  for (ActionId a : f.actions) actions.push_back(m.action_name(a));
  if (m.controller) {
    for (IStateId s : f.istates) istates.push_back(s == kAnyIState ? std::string("*") : m.controller->istates.name(s));
    for (MessageId c : f.messages) messages.push_back(m.controller->messages.name(c));
  }
  for (const WitnessStep& w : f.witness) witness.push_back({{"state", w.state}, {"probability", w.probability}});
  j["states"] = states;
  j["related_states"] = related;
  j["observations"] = names_of(m, f.observations);
  j["actions"] = actions;
  j["istates"] = istates;
  j["messages"] = messages;
  j["rules"] = f.rules;
  if (!f.witness.empty()) j["witness"] = witness;
  return j;
}

nlohmann::json num(const Number& n) { return n.value; }

nlohmann::json explain_json(const Model& m, const Explanation& e) {
  nlohmann::json j;
  j["p_failure"] = e.p_failure;
  j["p_stuck"] = e.p_stuck;
  nlohmann::json f = nlohmann::json::array();
  for (const auto& x : e.failures) {
    const ActRule& r = m.controller->act[static_cast<std::size_t>(x.rule)];
    nlohmann::json shared = nlohmann::json::array();
    for (StateId s : x.shared_with) shared.push_back(m.state_name(s));
    f.push_back({{"state", m.state_name(x.at)}, {"rule", x.rule + 1}, {"rule_text", rule_text(m, r)}, {"action", m.action_name(r.action)},
                 {"observation", m.obs_name(r.on)}, {"p", x.p}, {"p_shared_observation", x.p_shared},
                 {"observation_shared_with", shared}, {"p_after_move", x.p_after_move}});
  }
  j["failures"] = f;
  nlohmann::json bs = nlohmann::json::object();
  for (const auto& [s, p] : e.failure_by_state) bs[m.state_name(s)] = p;
  j["failure_by_state"] = bs;
  nlohmann::json st = nlohmann::json::array();
  for (const auto& s : e.stuck) st.push_back({{"state", m.state_name(s.state)}, {"p", s.p}, {"chain_states", s.chain_states}});
  j["stuck"] = st;
  nlohmann::json paths = nlohmann::json::array();
  for (const auto& p : e.paths) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& step : p.steps) steps.push_back({{"rule", step.act + 1}, {"entered", m.state_name(step.entered)}});
    paths.push_back({{"steps", steps}, {"fails_in", m.state_name(p.at)}, {"rule", p.rule + 1}, {"p", p.p}, {"text", path_text(m, p)}});
  }
  j["paths"] = paths;
  nlohmann::json flows = nlohmann::json::array();
  for (const auto& f : e.edge_flows) flows.push_back({{"from", m.state_name(f.from)}, {"to", m.state_name(f.to)}, {"p", f.p}});
  j["edge_flows"] = flows;
  j["paths_complete"] = e.paths_complete;
  j["unexplored"] = e.unexplored;
  return j;
}

nlohmann::ordered_json interval_json(const mc::ProportionInterval& ci) {
  return {{"estimate", ci.estimate},
          {"low", ci.low},
          {"high", ci.high},
          {"confidence", ci.confidence},
          {"method", std::string(mc::method_name(ci.method))}};
}

}  // namespace

std::string path_text(const Model& m, const FailurePath& p) {
  std::string t = m.state_name(m.task.start);
  for (const auto& step : p.steps)
    t += " --[" + rule_text(m, m.controller->act[static_cast<std::size_t>(step.act)]) + "]--> " + m.state_name(step.entered);
  return t + " --[" + rule_text(m, m.controller->act[static_cast<std::size_t>(p.rule)]) + "]--> fail";
}

nlohmann::json check_json(const CheckReport& rep) {
  const Model& m = rep.model.model;
  const ObservabilityReport& obs = rep.observability;
  const auto& ctl = rep.controller;
  nlohmann::json j;
  j["model"] = rep.model.source;
  j["name"] = m.name;
  j["robots"] = m.robots;
  j["states"] = m.state_count();
  j["terminal_states"] = m.task.terminals.size();
  j["edges"] = m.task.edges.size();
  j["observations"] = m.world.observations.size();
  j["actions"] = m.world.actions.size();
  j["rules"] = rep.rules;
  j["class"] = m.controller ? nlohmann::json(rep.controller_class) : nlohmann::json(nullptr);
  j["declared_class"] = m.controller && m.controller->declared ? nlohmann::json(m.controller->declared->str()) : nlohmann::json(nullptr);
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : rep.model.warnings) warnings.push_back({{"location", w.loc.str()}, {"message", w.message}});
  j["warnings"] = warnings;

  nlohmann::json states = nlohmann::json::array();
  for (StateId s : obs.states)
    states.push_back({{"state", m.state_name(s)},
                      {"observations", names_of(m, obs.observation_set[z(s)])},
                      {"unique", names_of(m, obs.unique[z(s)])}});
  nlohmann::json o;
  o["states"] = states;
  if (obs.closest)
    o["closest"] = {{"states", {m.state_name(obs.closest->a), m.state_name(obs.closest->b)}},
                    {"distance", obs.closest->value},
                    {"distance_exact", exact_text(obs.closest->exact)}};
  else
    o["closest"] = nullptr;
  o["closest_skipped"] = obs.closest_skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(obs.closest_skipped);
  j["observability"] = o;
  if (ctl) {
    nlohmann::json c;
    c["class"] = ctl->derived.str();
    c["declared_class"] = ctl->declared ? nlohmann::json(ctl->declared->str()) : nlohmann::json(nullptr);
    c["harmless_aliasing"] = ctl->aliasing.harmless;
    c["chain"] = {{"built", ctl->chain.built},
                  {"skipped", ctl->chain.built ? nlohmann::json(nullptr) : nlohmann::json(ctl->chain.skipped)},
                  {"states", ctl->chain.states},
                  {"transitions", ctl->chain.transitions},
                  {"closed_classes", ctl->chain.closed_classes},
                  {"exact", ctl->chain.exact},
                  {"lumped", ctl->chain.lumped},
                  {"success_reachable", ctl->chain.built ? nlohmann::json(ctl->chain.success_reachable) : nlohmann::json(nullptr)}};
    j["controller_checks"] = c;
  } else {
    j["controller_checks"] = nullptr;
  }
  nlohmann::json fs = nlohmann::json::array();
  for (const Finding& f : rep.findings) fs.push_back(finding_json(m, f));
  j["findings"] = fs;
  j["finding_counts"] = {{"error", rep.errors},
                         {"warning", count_severity(rep.findings, Severity::Warning)},
                         {"note", count_severity(rep.findings, Severity::Note)}};
  return j;
}

nlohmann::json analyze_json(const AnalyzeReport& rep) {
  const Model& m = rep.model.model;
  const AnalysisResult& res = rep.result;
  nlohmann::json j;
  j["model"] = rep.model.source;
  j["robots"] = res.robots;
  j["p_success"] = num(res.p_success);
  j["p_failure"] = num(res.p_failure);
  j["p_stuck"] = num(res.p_stuck);
  nlohmann::json term = nlohmann::json::object(), reach = nlohmann::json::object();
  for (const auto& [t, p] : res.terminal) term[m.state_name(t)] = num(p);
  for (StateId s = 0; s < m.state_count(); ++s) reach[m.state_name(s)] = num(res.reach[static_cast<std::size_t>(s)]);
  j["terminal"] = term;
  j["reach"] = reach;
  j["expected_rounds"] = res.expected_rounds ? nlohmann::json(res.expected_rounds->value) : nlohmann::json(nullptr);
  j["expected_rounds_success"] = res.expected_rounds_success ? nlohmann::json(res.expected_rounds_success->value) : nlohmann::json(nullptr);
  if (res.horizon)
    j["horizon"] = {{"rounds", res.horizon->rounds},
                    {"p_success", res.horizon->p_success.value},
                    {"p_failure", res.horizon->p_failure.value},
                    {"iterated_rounds", res.horizon->iterated},
                    {"error_bound", res.horizon->bound}};
  if (rep.bounds) {
    const BoxBoundsResult& b = *rep.bounds;
    auto point = [&](const BoxPoint& p) {
      nlohmann::json o = nlohmann::json::object();
      for (std::size_t k = 0; k < rep.bound_names.size(); ++k) o[rep.bound_names[k]] = p.point[k];
      return o;
    };
    j["p_success_bounds"] = {{"low", b.success.low},
                             {"high", b.success.high},
                             {"worst", point(b.worst)},
                             {"worst_p_success", b.worst.p_success},
                             {"best", point(b.best)},
                             {"best_p_success", b.best.p_success},
                             {"gap", std::max(b.gap_low, b.gap_high)},
                             {"gap_reached", b.reached},
                             {"boxes", b.boxes},
                             {"evaluations", b.evaluations},
                             {"seconds", b.seconds},
                             {"iteration_converged", b.converged},
                             {"method", "interval-chain IMC relaxation, branch and bound"}};
    j["p_failure_bounds"] = {{"low", b.failure.low}, {"high", b.failure.high}};
    // Infinite E[rounds] (P(stuck) > 0, or no finite bound proved) is null: JSON has no infinity.
    auto finite = [](double x) { return std::isinf(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
    j["expected_rounds_bounds"] = {{"low", finite(b.rounds.low)},
                                   {"high", finite(b.rounds.high)},
                                   {"lowest", point(b.rounds_lowest)},
                                   {"lowest_expected_rounds", finite(b.rounds_lowest.expected_rounds)},
                                   {"highest", point(b.rounds_highest)},
                                   {"highest_expected_rounds", finite(b.rounds_highest.expected_rounds)},
                                   {"gap", finite(std::max(b.rounds_gap_low, b.rounds_gap_high))},
                                   {"gap_relative", true},
                                   {"gap_reached", b.rounds_reached},
                                   {"boxes_added", b.rounds_boxes},
                                   {"method", "interval-chain IMC relaxation (value iteration below, checked fixpoint above), branch and bound"}};
  }
  if (rep.parametric) {
    const ParametricResult& p = *rep.parametric;
    nlohmann::json names = nlohmann::json::array(), point = nlohmann::json::object();
    for (std::size_t k = 0; k < p.parameters.free.size(); ++k) {
      const std::string& name = p.parameters.names[static_cast<std::size_t>(p.parameters.free[k])];
      names.push_back(name);
      point[name] = p.point[k].get_str();
    }
    j["parametric_parameters"] = names;
    j["p_success_function"] = p.p_success.sympy();
    j["p_failure_function"] = p.p_failure.sympy();
    j["parametric"] = {{"point", point},
                       {"p_success_at_point", p.p_success_at_point.get_str()},
                       {"p_failure_at_point", p.p_failure_at_point.get_str()},
                       {"checked_against_rational_solver", p.checked},
                       {"numerator_degree", p.p_success.numerator_degree()},
                       {"denominator_degree", p.p_success.denominator_degree()},
                       {"states", p.states},
                       {"components", p.components},
                       {"largest_component", p.largest_component},
                       {"build_seconds", p.build_seconds},
                       {"solve_seconds", p.solve_seconds},
                       {"check_seconds", p.check_seconds}};
  }
  j["states"] = res.states;
  j["transitions"] = res.transitions;
  j["stuck_states"] = res.stuck_states;
  j["lumped"] = res.lumped;
  j["underflow"] = res.underflow;
  j["underflow_source"] = res.tiny_probability ? nlohmann::json(res.tiny_probability->str()) : nlohmann::json(nullptr);
  j["solver"] = res.solver;
  j["residual"] = res.residual;
  j["build_seconds"] = res.build_seconds;
  j["solve_seconds"] = res.solve_seconds;
  if (res.p_success.exact) {
    j["p_success_exact"] = res.p_success.exact->get_str();
    j["p_failure_exact"] = res.p_failure.exact->get_str();
    j["p_stuck_exact"] = res.p_stuck.exact->get_str();
    nlohmann::json te = nlohmann::json::object(), re = nlohmann::json::object();
    for (const auto& [t, p] : res.terminal) te[m.state_name(t)] = p.exact->get_str();
    for (StateId s = 0; s < m.state_count(); ++s) re[m.state_name(s)] = res.reach[static_cast<std::size_t>(s)].exact->get_str();
    j["terminal_exact"] = te;
    j["reach_exact"] = re;
    j["expected_rounds_exact"] = res.expected_rounds ? nlohmann::json(res.expected_rounds->exact->get_str()) : nlohmann::json(nullptr);
    j["expected_rounds_success_exact"] =
        res.expected_rounds_success ? nlohmann::json(res.expected_rounds_success->exact->get_str()) : nlohmann::json(nullptr);
  }
  if (rep.explanation && rep.explain) j["explain"] = explain_json(m, *rep.explanation);
  if (rep.query) j["properties"] = properties_json(rep.properties, *rep.query);
  return j;
}

nlohmann::json properties_json(const std::vector<Property>& properties, const QueryResult& result) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < properties.size(); ++i) {
    const PropertyValue& v = result.values[i];
    nlohmann::json j;
    j["property"] = properties[i].text;
    j["normal_form"] = to_string(properties[i]);
    j["value"] = v.infinite ? nlohmann::json(nullptr) : nlohmann::json(v.value.value);
    j["infinite"] = v.infinite;
    if (v.value.exact) j["exact"] = v.value.exact->get_str();
    if (v.verdict) j["verdict"] = *v.verdict;
    a.push_back(j);
  }
  return a;
}

std::string stop_description(const mc::SimulationResult& r) {
  if (r.interrupted) return r.stopped_by + ", before the planned trials (so no stop rule's guarantee)";
  std::ostringstream s;
  switch (r.stop) {
    case mc::StopRule::Trials: return "the number of trials given by --trials";
    case mc::StopRule::Hoeffding:
      s << "n >= ln(2/delta)/(2 E^2) with E = " << r.precision << ", delta = " << 1.0 - r.confidence
        << " (Hoeffding): P(|estimate - p| >= E) <= delta for each of P(success), P(failure)";
      return s.str();
    case mc::StopRule::Paper:
      s << "the dissertation's rule: stopped when the estimate changed by less than " << r.precision << " between checks "
        << mc::kPaperBatch << " trials apart; NO coverage guarantee";
      return s.str();
  }
  return "";
}

nlohmann::ordered_json simulation_json(const ModelSummary& m, const mc::SimulationResult& r) {
  nlohmann::ordered_json j;
  j["model"] = m.path;
  j["name"] = m.name;
  j["robots"] = r.robots;
  j["trials"] = r.trials;
  j["seed"] = r.seed;
  j["threads"] = r.threads;
  j["max_rounds"] = r.max_rounds;
  nlohmann::ordered_json stop = {{"rule", std::string(mc::stop_rule_name(r.stop))}};
  if (r.stop != mc::StopRule::Trials) stop["precision"] = r.precision;
  // An interrupted run stopped where no rule chose to: the confidence intervals still hold for the
  // trials run, but not the precision --stop promised.
  stop["guarantee"] = r.stop != mc::StopRule::Paper && !r.interrupted;
  stop["interrupted"] = r.interrupted;
  stop["description"] = stop_description(r);
  j["stop"] = stop;
  j["successes"] = r.successes;
  j["failures"] = r.failures;
  j["timeouts"] = r.timeouts;
  j["stuck"] = r.stuck;
  j["p_success"] = interval_json(r.p_success);
  j["p_failure"] = interval_json(r.p_failure);
  j["p_timeout"] = interval_json(r.p_timeout);
  j["ended"] = r.rounds.count;
  j["mean_rounds"] = r.rounds.count ? nlohmann::ordered_json(r.rounds.mean) : nlohmann::ordered_json(nullptr);
  if (r.rounds.has_interval)
    j["mean_rounds_interval"] = {{"low", r.rounds.low},
                                 {"high", r.rounds.high},
                                 {"confidence", r.rounds.confidence},
                                 {"method", std::string(mc::kMeanIntervalMethod)}};
  else
    j["mean_rounds_interval"] = nullptr;
  nlohmann::ordered_json reach = nlohmann::ordered_json::object(), terminal = nlohmann::ordered_json::object();
  for (StateId s = 0; s < m.state_count(); ++s) {
    reach[m.states[static_cast<std::size_t>(s)]] = r.reach_fraction(s);
    if (m.terminal[static_cast<std::size_t>(s)]) terminal[m.states[static_cast<std::size_t>(s)]] = r.terminal_fraction(s);
  }
  j["reach"] = reach;
  j["terminal"] = terminal;
  j["rounds_simulated"] = r.rounds_simulated;
  j["interrupted"] = r.interrupted;
  j["stopped_by"] = r.interrupted ? nlohmann::ordered_json(r.stopped_by) : nlohmann::ordered_json(nullptr);
  j["underflow"] = m.tiny_probability.has_value();
  j["underflow_source"] = m.tiny_probability ? nlohmann::ordered_json(*m.tiny_probability) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();  // as `mrsc check --json` gives them
  for (const auto& [location, message] : m.warnings) warnings.push_back({{"location", location}, {"message", message}});
  j["warnings"] = warnings;
  return j;
}

std::string to_json(const CheckReport& report) { return json_text(check_json(report)); }
std::string to_json(const AnalyzeReport& report) { return json_text(analyze_json(report)); }
std::string to_json(const SimulateReport& report) { return json_text(simulation_json(report.model, report.result)); }

}  // namespace mrsc
