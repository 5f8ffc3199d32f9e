// What a synthesis method decided and why, as values: one entry per decision (an aliasing resolved
// with an observation, a message assigned, a generation of the GA), with the candidates it compared.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mrsc::synth {

// One alternative a method scored: a candidate observation, a chromosome, a start of the optimizer.
struct Candidate {
  std::string label;                // "<z>", "Comm(<z>, c) for S1", "start 2"
  double score = 0.0;               // what the method maximised (the entry's `score` says which)
  std::optional<double> tiebreak;   // the second key when scores tie (P(success) for method 2)
  bool chosen = false;
};

struct Decision {
  // baseline, alpha, aliasing, branch, unresolved, prune, message, no-message, unobservable, coloring,
  // act-rewrite, population, generation, start, optimum, rounding, note (docs/synthesis.md lists them).
  std::string kind;
  std::string text;                 // one or two sentences in the dissertation's vocabulary
  std::vector<std::string> rules;   // the rules this decision added or changed, in paper notation
  std::string score;                // what Candidate::score is ("P(reach S4)", "P(success)")
  std::vector<Candidate> candidates;
};

}  // namespace mrsc::synth
