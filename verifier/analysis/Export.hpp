// Writes the compiled chain for other tools: PRISM's explicit-model files (.tra, .lab, .sta) and a
// Graphviz picture, so that `prism -importtrans` checks the same number (docs/exact-analysis.md).
#pragma once

#include "model/Model.hpp"
#include "verifier/chain/AbsorbingChain.hpp"

#include <string>

namespace mrsc {

struct PrismFiles {
  std::string tra, lab, sta;  // the paths written
  int states = 0;             // including the two absorbing states
  std::int64_t transitions = 0;
};

// States 0..n-1 are the chain's transient states in build order (the initial state is 0), n is
// success and n+1 is failure, both with a self-loop. Labels: init, success, failure, stuck (states in
// closed classes). Throws InputError when a file cannot be written.
PrismFiles write_prism(const Model& model, const AbsorbingChain<double>& chain, const std::string& prefix);

// A DOT graph of the chain; refuses (InputError) chains with more than max_states states.
void write_dot(const Model& model, const AbsorbingChain<double>& chain, const std::string& path, int max_states = 500);

}  // namespace mrsc
