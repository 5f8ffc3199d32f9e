// The self-loop the PRISM export writes for a row (Export.hpp): 1 - (the row's other entries), moved
// by the fewest doubles needed for the row, summed left to right in file order, to be exactly 1.0.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <vector>

namespace mrsc {

// entries: the row as written, in file order; entries[self] is the chain's own self-loop and
// `others` the sum of the rest (the exit rate mrsc solves with is 1 - (self-loop) = others).
// Doubles: the double nearest (in steps between neighbouring doubles) to 1 - others (when that is positive, else nearest to the chain's
// value) among the positive doubles x <= 1 with which the left-to-right sum of the row is exactly 1.0;
// if there is none, the x on either side of the sum's jump over 1.0 whose sum is nearer 1 (1 - others
// or the chain's value when even the smallest positive x overshoots, or x = 1 does not reach 1). Rationals: 1 - others when
// positive (the exact self-loop), else the chain's value.
double closing_self_loop(const std::vector<double>& entries, std::size_t self, double others);
mpq_class closing_self_loop(const std::vector<mpq_class>& entries, std::size_t self, const mpq_class& others);

// The row's left-to-right sum in doubles with x in place of entries[self] (what a reader of the file
// adding its entries in order gets).
double row_sum_in_order(const std::vector<double>& entries, std::size_t self, double x);

}  // namespace mrsc
