// `mrsc export MODEL --prism PREFIX --parametric NAME...`: the chain in rational functions of named
// parameters as a PRISM-language DTMC, for `prism -param` (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <cstdint>
#include <string>

namespace mrsc {

// The PRISM text: one state variable s, one command per state. s = 0..n-1 are the chain's transient
// states in build order (the initial state is chain.initial), n is success and n+1 failure (each
// with a self-loop); every probability is a rational function of the free parameters, which are
// undefined constants (`const double NAME;`) for -param to range over. Labels "success", "failure".
std::string prism_parametric_model(const Model& model, const AbsorbingChain<RatFun>& chain, const RatFunParameters& parameters);

// Writes that text to `path` whole or not at all (model/Files.hpp); returns the bytes written.
std::uint64_t write_prism_parametric(const Model& model, const AbsorbingChain<RatFun>& chain, const RatFunParameters& parameters,
                                     const std::string& path);

}  // namespace mrsc
