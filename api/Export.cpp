// The facade's export (api/Export.hpp), moved out of cli/ExportCommand.cpp: the checks of the options,
// the chain in doubles or rationals, the files, the text and the --json object.
#include "mrsc/api/Export.hpp"

#include "mrsc/api/Json.hpp"
#include "mrsc/verifier/analysis/Export.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"
#include "mrsc/verifier/analysis/ParametricExport.hpp"

#include <algorithm>
#include <cfenv>
#include <type_traits>

namespace mrsc {
namespace {

template <class Scalar>
ExportReport write(const Model& m, const ExportRequest& opt) {
  BuildOptions b;
  b.max_states = opt.max_states;
  b.threads = opt.threads;
  b.lump = !opt.no_lumping;
  b.track_rules = opt.mid_round;  // the moment chain needs the task states each round passes through
  b.stop = opt.stop;
  for (const std::string& c : opt.sent) {
    auto id = m.controller->messages.find(c);
    if (!id) {
      std::string known;
      for (int k = 0; k < m.controller->messages.size() && k < 12; ++k) known += (k ? ", " : "") + m.controller->messages.name(k);
      throw InputError("--sent " + c + ": not a message of the controller" + (known.empty() ? std::string(" (it has no messages)") : " (its messages: " + known + ")"));
    }
    if (std::find(b.track_sent.begin(), b.track_sent.end(), *id) == b.track_sent.end()) b.track_sent.push_back(*id);
  }
  // The floating-point underflow flag over the build, as analyze's (verifier/analysis/Analysis.cpp).
  if constexpr (std::is_same_v<Scalar, double>) std::feclearexcept(FE_UNDERFLOW);
  AbsorbingChain<Scalar> chain = build_chain<Scalar>(m, b);
  ExportReport rep;
  if constexpr (std::is_same_v<Scalar, double>) {
    // A probability the file states below the normal range was converted when it was read, before
    // the flag was cleared: it is found from its exact value.
    rep.tiny_probability = first_tiny_probability(m);
    rep.underflow = std::fetestexcept(FE_UNDERFLOW) != 0 || rep.tiny_probability.has_value();
  }
  if (opt.built) opt.built();
  auto file = [&rep](const std::string& path, const char* kind, std::uint64_t bytes) { rep.files.push_back({path, kind, bytes}); };
  std::string& text = rep.text;
  if (!opt.dot.empty()) {
    file(opt.dot, "dot", write_dot(m, chain, opt.dot));
    text += "wrote " + opt.dot + " (" + std::to_string(chain.size()) + " transient states)\n";
  }
  const std::string exact = opt.exact ? " -exact" : "";
  if (!opt.prism.empty() && !opt.mid_round) {
    PrismFiles f = write_prism(m, chain, opt.prism);
    file(f.tra, "prism-transitions", f.tra_bytes);
    file(f.lab, "prism-labels", f.lab_bytes);
    file(f.sta, "prism-states", f.sta_bytes);
    text += "wrote " + f.tra + ", " + f.lab + ", " + f.sta + " (" + std::to_string(f.states) + " states, " +
            std::to_string(f.transitions) + " transitions; state " + std::to_string(chain.size()) + " is success, " +
            std::to_string(chain.size() + 1) + " is failure)\n" + "check with: prism -importtrans " + f.tra +
            " -importlabels " + f.lab + " -dtmc" + exact + " -pf 'P=? [ F \"success\" ]'\n";
  } else if (!opt.prism.empty()) {
    MomentChain<Scalar> mc = build_moment_chain(chain);
    PrismFiles f = write_prism_moments(m, chain, mc, opt.prism);
    file(f.tra, "prism-transitions", f.tra_bytes);
    file(f.lab, "prism-labels", f.lab_bytes);
    file(f.sta, "prism-states", f.sta_bytes);
    file(f.srew, "prism-state-rewards", f.srew_bytes);
    text += "wrote " + f.tra + ", " + f.lab + ", " + f.sta + ", " + f.srew + " (" + std::to_string(f.states) + " states, " +
            std::to_string(f.transitions) + " transitions; one round is " + std::to_string(f.steps_per_round) +
            " steps: mrsc's F<=K is PRISM's F<=" + std::to_string(f.steps_per_round) + "*K)\n" +
            "check with: prism -importtrans " + f.tra + " -importlabels " + f.lab + " -importstates " + f.sta +
            " -importstaterewards " + f.srew + " -dtmc" + exact + " -pf 'P=? [ F \"success\" ]'\n";
  }
  rep.robots = m.robots;
  rep.states = static_cast<std::uint64_t>(chain.size());
  rep.transitions = static_cast<std::uint64_t>(chain.transition_count());
  rep.lumped = !chain.representative.empty();
  rep.exact = opt.exact;
  rep.mid_round = opt.mid_round;
  return rep;
}

// --parametric: the chain in rational functions, written as PREFIX.pm.
ExportReport write_parametric(const Model& m, const ExportRequest& opt) {
  ParametricOptions p;
  p.parameters = opt.parametric;
  p.build.max_states = opt.max_states;
  p.build.lump = !opt.no_lumping;
  p.build.stop = opt.stop;
  RatFunParameters parameters;
  const AbsorbingChain<RatFun> chain = build_parametric_chain(m, p, parameters);
  if (opt.built) opt.built();
  ExportReport rep;
  const std::string path = opt.prism + ".pm";
  rep.files.push_back({path, "prism-model", write_prism_parametric(m, chain, parameters, path)});
  std::string ranges;  // prism -param takes them comma-separated
  for (const std::string& name : opt.parametric) ranges += (ranges.empty() ? "" : ",") + name + "=LOW:HIGH";
  rep.text = "wrote " + path + " (" + std::to_string(chain.size() + 2) + " states, probabilities as rational functions of the undefined constants " +
             ranges + ")\ncheck with: prism " + path + " -pf 'P=? [ F \"success\" ]' -param " + ranges + "\n";
  rep.robots = m.robots;
  rep.states = static_cast<std::uint64_t>(chain.size());
  rep.transitions = static_cast<std::uint64_t>(chain.transition_count());
  rep.lumped = !chain.representative.empty();
  rep.exact = true;
  rep.parametric = opt.parametric;
  return rep;
}

}  // namespace

void check_export_request(const ExportRequest& opt) {
  if (opt.prism.empty() && opt.dot.empty()) throw InputError("nothing to export: give --prism PREFIX and/or --dot FILE");
  if (opt.prism.empty() && (opt.exact || opt.mid_round)) throw InputError("--exact and --mid-round shape the --prism files: give --prism PREFIX");
  if (!opt.sent.empty() && !opt.mid_round) throw InputError("--sent labels the moments of the moment chain: give --mid-round too");
  if (!opt.parametric.empty() && (opt.prism.empty() || opt.exact || opt.mid_round || !opt.dot.empty()))
    throw InputError("--parametric writes PREFIX.pm, a PRISM-language model: give --prism PREFIX, without --exact, --mid-round or --dot");
}

ExportReport export_model(LoadedModel model, const ExportRequest& request) {
  check_export_request(request);
  if (request.robots) set_robots(model, *request.robots);
  const Model& m = model.model;
  require_controller(m);
  ExportReport rep;
  if (!request.parametric.empty()) {
    rep = write_parametric(m, request);
  } else if (!request.exact) {
    rep = write<double>(m, request);
  } else {
    require_exact_distributions(m);
    rep = write<mpq_class>(m, request);
  }
  rep.source = model.source;
  return rep;
}

nlohmann::ordered_json export_json(const ExportReport& rep) {
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& f : rep.files) files.push_back({{"path", f.path}, {"kind", f.kind}, {"bytes", f.bytes}});
  nlohmann::ordered_json j;
  j["model"] = rep.source;
  j["robots"] = rep.robots;
  j["states"] = rep.states;
  j["transitions"] = rep.transitions;
  j["lumped"] = rep.lumped;
  j["exact"] = rep.exact;
  j["mid_round"] = rep.mid_round;
  j["underflow"] = rep.underflow;
  j["underflow_source"] = rep.tiny_probability ? nlohmann::ordered_json(rep.tiny_probability->str()) : nlohmann::ordered_json(nullptr);
  if (!rep.parametric.empty()) j["parametric_parameters"] = rep.parametric;
  j["files"] = files;
  return j;
}

std::string to_json(const ExportReport& report) { return json_text(export_json(report)); }

}  // namespace mrsc
