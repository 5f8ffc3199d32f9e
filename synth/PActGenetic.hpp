// Method 4, Fig. 4.7 (Section 4.2.5): the PAct-NoIS-NoComm controller by a genetic algorithm over the
// probabilities of the baseline's Act rules (elitism, one-gene mutation, one-point crossover).
#pragma once

#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Synthesize.hpp"

namespace mrsc::synth {

SynthesisResult synthesize_pact_genetic(const Model& model, const SynthOptions& options, Evaluator& evaluator);

// How many chromosomes each operator makes per generation: elite >= 1; the rest of the population,
// if the percentages leave any, is filled with new random chromosomes.
struct GenerationPlan {
  int elite = 1, mutation = 0, crossover = 0, immigrants = 0;
};
GenerationPlan generation_plan(const GeneticOptions& options);

}  // namespace mrsc::synth
