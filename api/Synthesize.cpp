// The facade's synthesis (api/Synthesize.hpp), moved out of cli/SynthCommand.cpp: the method, the file
// with its header, the file read back, its analysis and design checks, and the --json object.
#include "mrsc/api/Synthesize.hpp"

#include "mrsc/api/Json.hpp"
#include "mrsc/model/ControllerClass.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <cstdio>

namespace mrsc {
namespace {

std::string short_num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// The -o file: a comment header with what was decided, then the model.
std::string file_text(const std::string& command, const synth::SynthesisResult& r, const Model& written) {
  std::string t = "# Synthesized by `" + command + "` (docs/synthesis.md), " + std::to_string(r.model.robots) +
                  " robots, evaluator: " + r.evaluator + ".\n";
  // No times here: the same run writes the same file.
  t += "# " + std::to_string(r.evaluations) + " evaluations. Decisions:\n";
  for (const auto& d : r.decisions) {
    if (d.kind == "generation") continue;
    std::string line = "#  [" + d.kind + "] " + d.text;
    for (char& ch : line)
      if (ch == '\n') ch = ' ';
    t += line + "\n";
    for (const auto& c : d.candidates) t += "#      " + std::string(c.chosen ? "* " : "  ") + c.label + "  " + short_num(c.score) + "\n";
    if (d.kind != "baseline")
      for (const auto& rule : d.rules) t += "#      " + rule + "\n";
  }
  return t + write_model_yaml(written);
}

nlohmann::json finding_json(const Model& m, const Finding& f) {
  nlohmann::json j;
  j["severity"] = std::string(severity_name(f.severity));
  j["code"] = f.code;
  j["message"] = f.message;
  j["location"] = f.loc.known() ? nlohmann::json(f.loc.str()) : nlohmann::json(nullptr);
  nlohmann::json states = nlohmann::json::array(), related = nlohmann::json::array();
  for (StateId s : f.states) states.push_back(m.state_name(s));
  for (StateId s : f.related_states) related.push_back(m.state_name(s));
  j["states"] = states;
  j["related_states"] = related;
  j["rules"] = f.rules;
  return j;
}

// Methods 2 and 3: the floor used and, with auto, every candidate's P(success); null for methods 1 and 4.
nlohmann::json noise_floor_json(const synth::SynthesisResult& r) {
  if (!r.noise_floor) return nullptr;
  nlohmann::json tried = nlohmann::json::array();
  for (const auto& t : r.noise_floor->tried)
    tried.push_back({{"floor", t.floor},
                     {"p_success", t.skipped.empty() ? nlohmann::json(t.p_success) : nlohmann::json(nullptr)},
                     {"evaluations", t.evaluations},
                     {"seconds", t.seconds},
                     {"chosen", t.chosen},
                     {"skipped", t.skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.skipped)}});
  return {{"mode", r.noise_floor->automatic ? "auto" : "given"}, {"chosen", r.noise_floor->chosen}, {"candidates", tried}};
}

}  // namespace

std::vector<std::string> SynthesizeReport::table() const {
  std::vector<std::string> lines;
  const Controller& c = *checked.controller;
  for (const auto& r : c.act) lines.push_back(rule_text(checked, r));
  for (const auto& r : c.istate) lines.push_back(rule_text(checked, r));
  for (const auto& r : c.comm) lines.push_back(rule_text(checked, r));
  return lines;
}

SynthesizeReport synthesize(LoadedModel model, const SynthesizeRequest& request) {
  SynthesizeReport rep;
  rep.source = model.source;
  rep.method = request.method;
  rep.output = request.output;
  const int file_robots = model.model.robots;
  if (request.robots) set_robots(model, *request.robots);
  synth::SynthOptions opts = request.options;
  opts.evaluator.stop = request.stop;
  rep.result = synth::synthesize(model.model, opts);
  const synth::SynthesisResult& r = rep.result;

  // The file keeps the input's `robots`; read it back so that the output is what the reader accepts.
  Model written = r.model;
  written.robots = file_robots;
  rep.file_text = file_text(request.command, r, written);
  if (request.write) request.write(rep.file_text);
  rep.checked = read_model_string(rep.file_text, request.output.empty() ? "<synthesized>" : request.output).model;
  Model& checked = rep.checked;
  checked.robots = r.model.robots;

  // The analysis of the result: exact, or Monte Carlo with the evaluator's trials and seed.
  if (opts.evaluator.kind == synth::EvaluatorKind::Exact) {
    AnalysisOptions ao;
    ao.build.max_states = opts.evaluator.max_states;
    ao.build.stop = request.stop;
    ao.solver.stop = request.stop;
    if (opts.objective.kind == synth::Objective::Kind::Within) ao.horizon = opts.objective.horizon;
    rep.exact = analyze(checked, ao);
  } else {
    mc::SimulationOptions so;
    so.trials = opts.evaluator.trials;
    so.seed = opts.evaluator.seed;
    so.threads = opts.evaluator.threads;
    so.stop_condition = request.stop;
    so.distribution = opts.evaluator.distribution;
    rep.monte_carlo = mc::simulate(checked, so);
    if (rep.monte_carlo->interrupted) poll(request.stop, "the Monte Carlo analysis of the synthesized controller");
  }

  // The design checks, as `mrsc check` runs them.
  rep.findings = check_observability(checked);
  ControllerCheckOptions co;
  co.max_states = opts.evaluator.max_states;
  co.stop = request.stop;
  const ControllerReport report = check_controller(checked, co);
  rep.findings.insert(rep.findings.end(), report.findings.begin(), report.findings.end());
  sort_by_severity(rep.findings);
  rep.errors = count_severity(rep.findings, Severity::Error);
  rep.controller_class = classify(*checked.controller).str();
  return rep;
}

nlohmann::json synthesize_json(const SynthesizeReport& rep) {
  const synth::SynthesisResult& r = rep.result;
  const Model& checked = rep.checked;
  nlohmann::json analysis;
  if (rep.exact) {
    const AnalysisResult& res = *rep.exact;
    analysis = {{"engine", "exact"}, {"p_success", res.p_success.value}, {"p_failure", res.p_failure.value},
                {"p_stuck", res.p_stuck.value}, {"states", res.states},
                {"expected_rounds", res.expected_rounds ? nlohmann::json(res.expected_rounds->value) : nlohmann::json(nullptr)}};
    if (res.horizon) {
      analysis["p_success_within"] = res.horizon->p_success.value;
      analysis["horizon"] = res.horizon->rounds;
    }
  } else {
    const mc::SimulationResult& res = *rep.monte_carlo;
    analysis = {{"engine", "mc"}, {"trials", res.trials}, {"p_success", res.p_success.estimate}, {"p_failure", res.p_failure.estimate},
                {"p_timeout", res.p_timeout.estimate},
                {"mean_rounds", res.rounds.count ? nlohmann::json(res.rounds.mean) : nlohmann::json(nullptr)}};
  }
  nlohmann::json j;
  j["model"] = rep.source;
  j["method"] = rep.method;
  j["robots"] = r.model.robots;
  j["evaluator"] = r.evaluator;
  j["class"] = rep.controller_class;
  nlohmann::json ctl;
  auto list = [&](const auto& rules) {
    nlohmann::json l = nlohmann::json::array();
    for (const auto& rule : rules) l.push_back(rule_text(checked, rule));
    return l;
  };
  ctl["initial"] = checked.controller->istates.name(checked.controller->initial);
  ctl["istate"] = list(checked.controller->istate);
  ctl["comm"] = list(checked.controller->comm);
  ctl["act"] = list(checked.controller->act);
  j["controller"] = ctl;
  j["table"] = rep.table();
  nlohmann::json ds = nlohmann::json::array();
  for (const auto& d : r.decisions) {
    nlohmann::json cs = nlohmann::json::array();
    for (const auto& c : d.candidates)
      cs.push_back({{"label", c.label}, {"score", c.score}, {"tiebreak", c.tiebreak ? nlohmann::json(*c.tiebreak) : nlohmann::json(nullptr)},
                    {"chosen", c.chosen}});
    ds.push_back({{"kind", d.kind}, {"text", d.text}, {"rules", d.rules}, {"score", d.score}, {"candidates", cs}});
  }
  j["decisions"] = ds;
  j["noise_floor"] = noise_floor_json(r);
  j["evaluations"] = r.evaluations;
  j["evaluation_seconds"] = r.evaluation_seconds;
  j["seconds"] = r.seconds;
  j["analysis"] = analysis;
  nlohmann::json fs = nlohmann::json::array();
  for (const Finding& f : rep.findings) fs.push_back(finding_json(checked, f));
  j["findings"] = fs;
  j["finding_counts"] = {{"error", rep.errors},
                         {"warning", count_severity(rep.findings, Severity::Warning)},
                         {"note", count_severity(rep.findings, Severity::Note)}};
  j["output"] = rep.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(rep.output);
  return j;
}

std::string to_json(const SynthesizeReport& report) { return json_text(synthesize_json(report)); }

}  // namespace mrsc
