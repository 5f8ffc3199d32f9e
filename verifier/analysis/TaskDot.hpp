// `mrsc analyze --dot`: the task DAG as a designer reads it, in Graphviz text: P(reached) per task
// state, P(moving along it) per edge, and where failure and stuck mass ends, so the weak step shows.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Explain.hpp"

#include <string>

namespace mrsc {

// The DOT text. Every task state is node s<id> labelled with its name, "reached p" and, where
// nonzero, "failure p", "stuck p" (explain's failure_by_state and stuck) or "success p" (analyze's
// terminal); the fill reddens with the failure and stuck mass that ends there, relative to the
// state where most ends. Terminals have a double border, the start a bold one, unreached states
// are grey and dashed. Every task edge is labelled with explain's edge flow, its pen as wide as the
// flow is large; an edge no trial takes is dashed and grey.
std::string task_dot(const Model& model, const AnalysisResult& analysis, const Explanation& explanation);

}  // namespace mrsc
