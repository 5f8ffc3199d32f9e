// The task-DAG picture of `analyze --dot` (TaskDot.hpp): plain DOT text, no layout of our own;
// `dot -Tsvg` (or `analyze --svg`) draws it top to bottom, start first.
#include "mrsc/verifier/analysis/TaskDot.hpp"

#include "mrsc/verifier/analysis/ExportFile.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

namespace mrsc {
namespace {

// Six significant digits: enough to read and to compare, short enough for a node.
std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Graphviz's "H S V" colour form: red, as saturated as `share` (0 white, 1 the strongest red).
std::string red(double share) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f %.3f %.3f", 0.0, 0.85 * std::clamp(share, 0.0, 1.0), 1.0);
  return buf;
}

}  // namespace

std::string task_dot(const Model& model, const AnalysisResult& analysis, const Explanation& explanation) {
  const auto n = static_cast<std::size_t>(model.state_count());
  std::vector<double> failure(n, 0.0), stuck(n, 0.0), success(n, 0.0);
  for (const auto& [s, p] : explanation.failure_by_state) failure[static_cast<std::size_t>(s)] += p;
  for (const auto& s : explanation.stuck) stuck[static_cast<std::size_t>(s.state)] += s.p;
  for (const auto& [t, p] : analysis.terminal) success[static_cast<std::size_t>(t)] = p.value;
  double most_lost = 0.0;  // the colour scale: the state where the most failure and stuck mass ends
  for (std::size_t s = 0; s < n; ++s) most_lost = std::max(most_lost, failure[s] + stuck[s]);

  std::ostringstream o;
  o << "digraph task {\n  rankdir=TB;\n"
    << "  node [shape=box, style=\"rounded,filled\", fillcolor=white, fontname=\"Helvetica\"];\n"
    << "  edge [fontname=\"Helvetica\"];\n";
  std::string title = model.name.empty() ? model.file : model.name;
  o << "  labelloc=b;\n  fontname=\"Helvetica\";\n  label=\"" << dot_escaped(title) << ", " << analysis.robots << (analysis.robots == 1 ? " robot" : " robots")
    << ": P(success) " << num(analysis.p_success.value) << ", P(failure) " << num(analysis.p_failure.value) << ", P(stuck) "
    << num(analysis.p_stuck.value)
    << "\\nred: failure and stuck mass ending in the state (darkest = most)"
       "\\nedges: P(the trial moves along it), wider = more; dashed grey: never taken\";\n";

  for (StateId s = 0; s < model.state_count(); ++s) {
    const auto k = static_cast<std::size_t>(s);
    const double reach = analysis.reach.at(k).value;
    std::string label = dot_escaped(model.state_name(s)) + "\\nreached " + num(reach);
    if (success[k] > 0) label += "\\nsuccess " + num(success[k]);
    if (failure[k] > 0) label += "\\nfailure " + num(failure[k]);
    if (stuck[k] > 0) label += "\\nstuck " + num(stuck[k]);
    std::string style = "rounded,filled";
    std::string extra;
    if (s == model.task.start) style += ",bold";
    if (reach == 0) {
      style += ",dashed";
      extra += ", color=grey60, fontcolor=grey60";
    }
    if (model.task.is_terminal(s)) extra += ", peripheries=2";
    const double lost = failure[k] + stuck[k];
    const std::string fill = model.task.is_terminal(s) && reach > 0 ? "\"0.333 0.150 1.000\"" : (lost > 0 ? "\"" + red(lost / most_lost) + "\"" : "white");
    o << "  s" << s << " [label=\"" << label << "\", style=\"" << style << "\", fillcolor=" << fill << extra << "];\n";
  }
  for (const EdgeFlow& e : explanation.edge_flows) {
    o << "  s" << e.from << " -> s" << e.to << " [label=\"" << num(e.p) << "\"";
    if (e.p > 0) o << ", penwidth=" << num(1.0 + 5.0 * e.p);
    else o << ", style=dashed, color=grey60, fontcolor=grey60";
    o << "];\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace mrsc
