// Method 2, Fig. 4.5 (Section 4.2.3): the DAct-IS-NoComm controller. Internal-state transitions on
// observations that first occur between aliased occurrences, and right after every task branch.
#pragma once

#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Synthesize.hpp"

namespace mrsc::synth {

SynthesisResult synthesize_dact_is_nocomm(const Model& model, const SynthOptions& options, Evaluator& evaluator);

}  // namespace mrsc::synth
