// `mrsc color MODEL`: the communication graph colouring of Section 4.2.4.3 (Fig. 4.6 steps 2-3,
// Eq. 4.1): X_c, X_a, X_m per state, the interference graph, greedy and exact colourings, Comm rules.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/checks/Coloring.hpp"
#include "mrsc/verifier/checks/CommunicationSets.hpp"
#include "mrsc/verifier/checks/InterferenceGraph.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <sstream>
#include <iostream>

namespace mrsc::cli {
namespace {

struct ColorOptions {
  std::string model;
  bool all = false;
  double time_limit = 10.0;
  std::string dot;
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

nlohmann::json names_of(const Model& m, const std::vector<ObsId>& xs) {
  nlohmann::json a = nlohmann::json::array();
  for (ObsId x : xs) a.push_back(m.obs_name(x));
  return a;
}

std::string message_name(int color) { return "c" + std::to_string(color); }

std::string why_text(const Model& m, const InterferenceGraph& g, const InterferenceEdge& e) {
  const std::string xi = m.obs_name(g.vertices[z(e.a)].obs), xj = m.obs_name(g.vertices[z(e.b)].obs);
  const Interference& w = e.why;
  if (w.rule == 1) return "case 1: both occur in " + m.state_name(w.s_u);
  const std::string guarded = w.rule == 2 ? xj : xi, other = w.rule == 2 ? xi : xj;
  return "case " + std::to_string(w.rule) + ": " + m.obs_name(w.via) + " in X_a(" + m.state_name(w.s_v) + ") and " + other +
         " both occur in " + m.state_name(w.s_u) + ", and " + guarded + " is in X_m(" + m.state_name(w.s_v) + ")";
}

// The Act rules of Fig. 4.6, lines 25-28, for one state: each (x, a) correct there needs the messages
// assigned to the state's chosen observations.
std::vector<std::string> act_rules_needing(const Model& m, const CommunicationPlan& plan, const std::vector<ActRule>& rules,
                                           const InterferenceGraph& g, const Coloring& col, StateId s) {
  std::vector<int> msgs;
  for (std::size_t k = 0; k < g.vertices.size(); ++k)
    if (g.vertices[k].state == s) msgs.push_back(col.color[k]);
  std::sort(msgs.begin(), msgs.end());
  msgs.erase(std::unique(msgs.begin(), msgs.end()), msgs.end());
  std::string needs = "{";
  for (std::size_t i = 0; i < msgs.size(); ++i) needs += (i ? ", " : "") + message_name(msgs[i]);
  needs += "}";
  std::vector<std::string> out;
  for (ObsId x : plan.of(s).action)
    for (const ActRule& r : rules) {
      if (r.on != x) continue;
      bool correct = false;
      if (const ActionEffect* e = m.world.P.find(s, r.action))
        for (const auto& o : e->outcomes)
          if (o.kind == Outcome::Kind::Task && !o.p.is_zero() && m.task.is_edge(s, o.target)) correct = true;
      std::string text = "Act(" + m.obs_name(x) + ", *, " + needs + ", " + m.action_name(r.action) + ") = 1";
      if (correct && std::find(out.begin(), out.end(), text) == out.end()) out.push_back(text);
    }
  return out;
}

// A name inside a Graphviz double-quoted string.
std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void write_dot(const std::string& path, const Model& m, const InterferenceGraph& g, const Coloring& col) {
  static const char* palette[] = {"lightblue", "lightpink", "palegreen", "khaki", "plum", "lightsalmon",
                                  "lightcyan", "wheat", "thistle", "lightgray", "aquamarine", "peachpuff"};
  std::ostringstream f;
  f << "// Interference graph of Eq. 4.1 for " << (m.file.empty() ? m.name : m.file) << ": one vertex per observation\n"
    << "// chosen for a message, an edge where two must not share one; the fill colour is the message.\n";
  f << "graph interference {\n  node [style=filled, shape=box, fontname=\"Helvetica\"];\n";
  for (std::size_t k = 0; k < g.vertices.size(); ++k) {
    const auto& v = g.vertices[k];
    std::string label = dot_escape(m.obs_name(v.obs)) + "\\n" + dot_escape(m.state_name(v.state)) + ", " + message_name(col.color[k]);
    f << "  v" << k << " [label=\"" << label << "\", fillcolor=" << palette[z(col.color[k]) % 12] << "];\n";
  }
  for (const auto& e : g.edges) f << "  v" << e.a << " -- v" << e.b << " [label=\"" << e.why.rule << "\"];\n";
  f << "}\n";
  OutputFile out(path);
  out.write(f.str());
  out.commit();
}

int run_color(const ColorOptions& opt) {
  if (!std::isfinite(opt.time_limit) || opt.time_limit < 0) throw InputError("--time-limit must be a number of seconds >= 0");
  LoadedModel r = load_model(opt.model, opt.json, max_input_bytes(*opt.run), parameter_settings(*opt.run));
  const Model& m = r.model;
  bool from_controller = false;
  const std::vector<ActRule> rules = action_rules_for_coloring(m, &from_controller);
  const CommunicationPlan plan = communication_sets(m, rules);
  const std::vector<PickedObservation> chosen = opt.all ? all_message_observations(plan) : pick_message_observations(m, plan);
  const InterferenceGraph g = interference_graph(m, plan, chosen);
  const Coloring greedy = color_greedy(g.graph);
  auto t0 = std::chrono::steady_clock::now();
  const Coloring exact = color_exact(g.graph, opt.time_limit);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!opt.dot.empty()) write_dot(opt.dot, m, g, exact);

  std::vector<std::string> comm;
  for (std::size_t k = 0; k < g.vertices.size(); ++k)
    comm.push_back("Comm(" + m.obs_name(g.vertices[k].obs) + ", " + message_name(exact.color[k]) + ") = 1");
  const std::string source = from_controller ? "controller" : "baseline";

  if (opt.json) {
    nlohmann::json j;
    j["model"] = opt.model;
    j["action_rules"] = source;
    j["all"] = opt.all;
    nlohmann::json states = nlohmann::json::array();
    for (StateId s = 0; s < m.state_count(); ++s) {
      if (m.task.is_terminal(s)) continue;
      const StateCommSets& sets = plan.of(s);
      nlohmann::json picked = nlohmann::json::array();
      for (const auto& v : g.vertices)
        if (v.state == s) picked.push_back(m.obs_name(v.obs));
      states.push_back({{"state", m.state_name(s)},
                        {"X_c", names_of(m, sets.unique)},
                        {"X_a", names_of(m, sets.action)},
                        {"X_m", names_of(m, sets.message)},
                        {"chosen", picked},
                        {"act", act_rules_needing(m, plan, rules, g, exact, s)}});
    }
    j["states"] = states;
    nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
    for (std::size_t k = 0; k < g.vertices.size(); ++k)
      vertices.push_back({{"observation", m.obs_name(g.vertices[k].obs)},
                          {"state", m.state_name(g.vertices[k].state)},
                          {"greedy", message_name(greedy.color[k])},
                          {"message", message_name(exact.color[k])}});
    for (const auto& e : g.edges) {
      nlohmann::json je = {{"a", m.obs_name(g.vertices[z(e.a)].obs)}, {"b", m.obs_name(g.vertices[z(e.b)].obs)}, {"case", e.why.rule},
                           {"s_u", m.state_name(e.why.s_u)}};
      je["s_v"] = e.why.s_v >= 0 ? nlohmann::json(m.state_name(e.why.s_v)) : nlohmann::json(nullptr);
      je["via"] = e.why.via >= 0 ? nlohmann::json(m.obs_name(e.why.via)) : nlohmann::json(nullptr);
      edges.push_back(je);
    }
    j["vertices"] = vertices;
    j["edges"] = edges;
    j["greedy"] = {{"messages", greedy.colors}, {"proved_optimal", greedy.proved_optimal}};
    j["exact"] = {{"messages", exact.colors},     {"proved_optimal", exact.proved_optimal}, {"lower_bound", exact.lower_bound},
                  {"timed_out", exact.timed_out}, {"nodes", exact.nodes},                   {"seconds", seconds}};
    j["comm"] = comm;
    std::cout << json_text(j) << "\n";
    return 0;
  }

  std::cout << opt.model << (m.name.empty() ? "" : " \"" + m.name + "\"") << ": communication graph colouring (Section 4.2.4.3)\n";
  std::cout << "  X_a from      "
            << (from_controller ? "the controller's " + std::to_string(rules.size()) + " Act rules with p > 0"
                                : "the Fig. 4.4 baseline (" + std::to_string(rules.size()) + " rules; the model has no controller)")
            << "\n";
  std::cout << "  chosen        " << (opt.all ? "every observation of every X_m (--all)"
                                              : "one observation of each X_m: the highest O(s, x), ties by name")
            << "\n\n";
  for (StateId s = 0; s < m.state_count(); ++s) {
    if (m.task.is_terminal(s)) continue;
    const StateCommSets& sets = plan.of(s);
    std::cout << "  " << m.state_name(s) << "\n    X_c " << obs_set_text(m, sets.unique) << "\n    X_a " << obs_set_text(m, sets.action)
              << "\n    X_m " << obs_set_text(m, sets.message)
              << (sets.message.empty() ? (sets.unique.empty() && !sets.action.empty()
                                              ? "   (no observation unique to it: no message can identify it)"
                                              : "   (no message needed)")
                                       : "")
              << "\n";
  }
  std::cout << "\n  interference graph (Eq. 4.1): " << g.vertices.size() << " vertices, " << g.edges.size() << " edges\n";
  for (const auto& e : g.edges)
    std::cout << "    " << m.obs_name(g.vertices[z(e.a)].obs) << " -- " << m.obs_name(g.vertices[z(e.b)].obs) << "   ("
              << why_text(m, g, e) << ")\n";
  std::cout << "\n  greedy (Boost.Graph, smallest-last order)   " << greedy.colors << " message" << (greedy.colors == 1 ? "" : "s") << "\n";
  std::cout << "  exact (DSATUR branch and bound)            " << exact.colors << " message" << (exact.colors == 1 ? "" : "s");
  if (exact.proved_optimal) std::cout << ", optimal (proved)";
  else std::cout << ", best found in " << fixed(seconds, 3) << " s: not proved optimal (--time-limit " << opt.time_limit
                 << " s; lower bound " << exact.lower_bound << ")";
  std::cout << "\n\n  communication function (Fig. 4.6, lines 22-24)\n";
  if (comm.empty()) std::cout << "    none: no task state needs a message (every X_m is empty)\n";
  for (const auto& c : comm) std::cout << "    " << c << "\n";
  bool header = false;
  for (StateId s = 0; s < m.state_count(); ++s) {
    if (m.task.is_terminal(s)) continue;
    auto acts = act_rules_needing(m, plan, rules, g, exact, s);
    bool has_vertex = std::any_of(g.vertices.begin(), g.vertices.end(), [&](const PickedObservation& v) { return v.state == s; });
    if (!has_vertex) continue;
    if (!header) std::cout << "\n  action rules that then need the messages (Fig. 4.6, lines 25-28)\n";
    header = true;
    for (const auto& a : acts) std::cout << "    " << a << "   (" << m.state_name(s) << ")\n";
  }
  if (!opt.dot.empty()) std::cout << "\n  graph written to " << opt.dot << "\n";
  return 0;
}

}  // namespace

void register_color(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<ColorOptions>();
  CLI::App* cmd = app.add_subcommand("color", "Communication graph colouring: assign messages to observations (Section 4.2.4.3)");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_flag("--all", opt->all, "Colour every observation of every X_m, not one per state");
  cmd->add_option("--time-limit", opt->time_limit, "Seconds for the exact colouring; then the best found is reported")->capture_default_str();
  cmd->add_option("--dot", opt->dot, "Write the interference graph in Graphviz format to this file");
  cmd->add_flag("--json", opt->json, "Print one JSON object");
  add_run_options(cmd, opt->run, false);
  add_param_option(cmd, opt->run);
  cmd->callback([&run, opt] { run = [opt] { return run_color(*opt); }; });
}

}  // namespace mrsc::cli
