// Method 3, Fig. 4.6 (Section 4.2.4): the DAct-NoIS-Comm controller. Per task state whose actions can
// fire elsewhere, a message sent on an observation of that state; messages assigned by colouring Eq. 4.1.
#pragma once

#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Synthesize.hpp"

namespace mrsc::synth {

SynthesisResult synthesize_dact_nois_comm(const Model& model, const SynthOptions& options, Evaluator& evaluator);

}  // namespace mrsc::synth
