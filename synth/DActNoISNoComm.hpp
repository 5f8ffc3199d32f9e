// Method 1, Fig. 4.4 (Section 4.2.2): the DAct-NoIS-NoComm controller, Act(x, *, {}, a) = 1 for every
// task edge (u, v), x observable in u and a with P(u, a, v) > 0; the baseline of methods 2-4.
#pragma once

#include "mrsc/synth/Decision.hpp"
#include "mrsc/synth/Synthesize.hpp"

#include <gmpxx.h>

#include <vector>

namespace mrsc::synth {

// The probability that (x, a) is correct (Section 4.2.2.3, the alpha variant): for a robot that observes
// x in a non-terminal task state drawn uniformly from those reachable from the start, the probability
// that doing a moves the task along a task edge:
//   sum_s O(s, x) * sum_{v child of s} P(s, a, v)  /  sum_s O(s, x).
// 0 when x occurs in no reachable state. Exact.
mpq_class probability_correct(const Model& model, ObsId x, ActionId a);

// The Fig. 4.4 rules (verifier/checks baseline_act_rules, the same the `mrsc color` command uses),
// filtered by alpha when given. Appends its decisions to *log when log is not null.
std::vector<ActRule> baseline_rules(const Model& model, const BaselineOptions& options, std::vector<Decision>* log);

SynthesisResult synthesize_dact_nois_nocomm(const Model& model, const SynthOptions& options);

}  // namespace mrsc::synth
