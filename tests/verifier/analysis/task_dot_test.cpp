// analyze --dot's picture of the task DAG (TaskDot.hpp): every task state and edge is in it with its
// numbers (read back from the text and compared), the styles say which states end trials and which
// edges are never taken, and Graphviz's dot reads it (when it is installed).
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"
#include "mrsc/verifier/analysis/TaskDot.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>

using namespace mrsc;

namespace {

struct Picture {
  AnalysisResult analysis;
  Explanation explanation;
  std::string dot;
};

Picture draw(const Model& m) {
  Picture p;
  p.analysis = analyze(m, AnalysisOptions{});
  ExplainOptions o;
  o.paths = 0;
  p.explanation = explain(m, o);
  p.dot = task_dot(m, p.analysis, p.explanation);
  return p;
}

// The attribute list of node `s<id>`, or "" when there is none.
std::string node_attributes(const std::string& dot, StateId s) {
  std::smatch match;
  const std::regex line("\\n  s" + std::to_string(s) + " \\[([^\\n]*)\\];\\n");
  return std::regex_search(dot, match, line) ? match[1].str() : "";
}

// The attribute list of edge `s<from> -> s<to>`, or "".
std::string edge_attributes(const std::string& dot, StateId from, StateId to) {
  std::smatch match;
  const std::regex line("\\n  s" + std::to_string(from) + " -> s" + std::to_string(to) + " \\[([^\\n]*)\\];\\n");
  return std::regex_search(dot, match, line) ? match[1].str() : "";
}

// The number after `key ` in a label ("reached 0.25"; an edge's label is the number alone, key ""),
// or -1 when the label has none.
double label_number(const std::string& attributes, const std::string& key) {
  std::smatch match;
  const std::regex number("(?:\"|\\\\n)" + (key.empty() ? "" : key + " ") + "([-0-9.e+]+)");
  return std::regex_search(attributes, match, number) ? std::stod(match[1].str()) : -1.0;
}

bool graphviz_installed() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

// `dot -Tsvg` on the text: its exit status (0 when it read and drew the graph).
int run_dot(const std::string& text) {
  std::FILE* p = ::popen("dot -Tsvg >/dev/null", "w");
  REQUIRE(p != nullptr);
  std::fwrite(text.data(), 1, text.size(), p);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("the picture names every task state and edge with its numbers, on random models", "[taskdot]") {
  int dashed = 0, unreached = 0, failing = 0, stuck = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    INFO("seed " << seed);
    const Model m = test::random_model(seed);
    const Picture p = draw(m);
    INFO(p.dot);
    REQUIRE(p.dot.rfind("digraph task {\n", 0) == 0);
    REQUIRE(p.dot.size() >= 2);
    CHECK(p.dot.substr(p.dot.size() - 2) == "}\n");
    std::map<StateId, double> failure(p.explanation.failure_by_state.begin(), p.explanation.failure_by_state.end());
    std::map<StateId, double> stuck_in;
    for (const auto& s : p.explanation.stuck) stuck_in[s.state] += s.p;
    for (StateId s = 0; s < m.state_count(); ++s) {
      INFO("state " << m.state_name(s));
      const std::string a = node_attributes(p.dot, s);
      REQUIRE(!a.empty());
      CHECK(a.find("label=\"" + m.state_name(s) + "\\n") != std::string::npos);
      const double reach = p.analysis.reach[static_cast<std::size_t>(s)].value;
      CHECK(label_number(a, "reached") == Approx(reach).epsilon(1e-5).margin(1e-300));
      CHECK((a.find("peripheries=2") != std::string::npos) == m.task.is_terminal(s));
      CHECK((a.find("bold") != std::string::npos) == (s == m.task.start));
      if (failure[s] > 0) {
        CHECK(label_number(a, "failure") == Approx(failure[s]).epsilon(1e-5));
        ++failing;
      } else {
        CHECK(label_number(a, "failure") == -1.0);
      }
      if (stuck_in[s] > 0) {
        CHECK(label_number(a, "stuck") == Approx(stuck_in[s]).epsilon(1e-5));
        ++stuck;
      }
      if (reach == 0) {
        CHECK(a.find("dashed") != std::string::npos);
        ++unreached;
      }
    }
    for (const auto& [t, q] : p.analysis.terminal)
      if (q.value > 0) CHECK(label_number(node_attributes(p.dot, t), "success") == Approx(q.value).epsilon(1e-5));
    for (const EdgeFlow& f : p.explanation.edge_flows) {
      INFO("edge " << m.state_name(f.from) << " -> " << m.state_name(f.to));
      const std::string a = edge_attributes(p.dot, f.from, f.to);
      REQUIRE(!a.empty());
      CHECK(label_number(a, "") == Approx(f.p).epsilon(1e-5).margin(1e-300));
      CHECK((a.find("style=dashed") != std::string::npos) == (f.p == 0));
      if (f.p == 0) ++dashed;
    }
    if (graphviz_installed()) CHECK(run_dot(p.dot) == 0);
  }
  // The random models show every kind of mark at least once.
  CHECK(dashed > 0);
  CHECK(unreached > 0);
  CHECK(failing > 0);
  CHECK(stuck > 0);
}

TEST_CASE("the stateless aliasing picture: S0 is where most is lost, so it is the reddest", "[taskdot]") {
  const Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;  // 2 robots
  const Picture p = draw(m);
  const std::string s0 = node_attributes(p.dot, 0), s1 = node_attributes(p.dot, 1);
  CHECK(label_number(s0, "failure") == 0.5);
  CHECK(label_number(s1, "failure") == 0.25);
  CHECK(s0.find("fillcolor=\"0.000 0.850 1.000\"") != std::string::npos);  // the most: full red
  CHECK(s1.find("fillcolor=\"0.000 0.425 1.000\"") != std::string::npos);  // half of it: half as red
  CHECK(label_number(edge_attributes(p.dot, 0, 1), "") == 0.5);
  CHECK(label_number(edge_attributes(p.dot, 1, 2), "") == 0.25);
  CHECK(p.dot.find("P(success) 0.25, P(failure) 0.75, P(stuck) 0") != std::string::npos);
}

TEST_CASE("names with quotes and backslashes are escaped in the picture", "[taskdot]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/stateless.yaml").model;
  m.name = "a \"quoted\\ name";
  const Picture p = draw(m);
  CHECK(p.dot.find("label=\"a \\\"quoted\\\\ name, 2 robots") != std::string::npos);
  if (graphviz_installed()) CHECK(run_dot(p.dot) == 0);
}
