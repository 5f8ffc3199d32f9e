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
  std::uint64_t tra_bytes = 0, lab_bytes = 0, sta_bytes = 0;  // the sizes written
};

// States 0..n-1 are the chain's transient states in build order (the initial state is 0), n is
// success and n+1 is failure, both with a self-loop. Labels: init, success, failure, stuck (states in
// closed classes). Each file is written whole or not at all (model/Files.hpp): InputError when one
// cannot be created, ResourceError when writing fails (a full disk). All three are written before
// any is committed, so a failure while writing replaces none of them.
PrismFiles write_prism(const Model& model, const AbsorbingChain<double>& chain, const std::string& prefix);

// A DOT graph of the chain; refuses (InputError) chains with more than max_states states. Returns the
// bytes written.
std::uint64_t write_dot(const Model& model, const AbsorbingChain<double>& chain, const std::string& path, int max_states = 500);

}  // namespace mrsc
