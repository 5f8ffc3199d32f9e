// The parts of a sweep done by several processes (SweepShare, api/Sweep.hpp) as text, and the whole
// report put back together from them, in grid order: what mpirun -np K mrsc sweep exchanges.
#pragma once

#include "mrsc/api/Sweep.hpp"

#include <string>
#include <vector>

namespace mrsc {

// This process's points and cells, every double as its 64 bits and every rational as exact text, so
// that the report put together is the one a single process computes, bit for bit.
std::string encode_sweep_part(const SweepReport& part);

// The whole report from the parts of shares 0 .. parts.size() - 1 of `request` (`head`: any part's
// report, for the model's name and the grid). Throws std::logic_error when a part does not hold the
// jobs its share should (a bug, not input).
SweepReport merge_sweep_parts(const SweepReport& head, const SweepRequest& request, const std::vector<std::string>& parts);

}  // namespace mrsc
