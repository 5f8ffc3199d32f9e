// Folds a robot's steps 1-4 of a round (docs/semantics.md) into one alias table per (task state,
// internal state) for the Monte Carlo engine; step 4 is left to ActTables where it depends on Cr.
#pragma once

#include "mrsc/montecarlo/CompiledModel.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace mrsc::mc {

// Fills round_alias, round_begin, round_outcomes and deferred of a task-graph world and sets
// `folded`; leaves the model unfolded when the tables would be too large. `observed[s]` is
// O(s, .) as (observation or kNoObservation, probability), zero probabilities left out.
void fold_rounds(CompiledModel& c, const std::vector<std::vector<std::pair<std::int32_t, double>>>& observed);

// Step 4 for deferred context k once Cr is known: appends its table (values: an action or
// CompiledModel::kIdle) to `out`.
void build_act_table(const CompiledModel& c, std::size_t k, std::uint64_t cr, std::vector<AliasCell>& out);

}  // namespace mrsc::mc
