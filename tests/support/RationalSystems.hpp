// Exact linear algebra for the tests' brute-force evaluators (BruteForce.cpp, BruteForceProperties.cpp):
// dense rational Gaussian elimination and the least fixed point of x = Q x + b. Shares no engine code.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <map>
#include <vector>

namespace mrsc::test {

using Rows = std::vector<std::map<std::size_t, mpq_class>>;  // sparse rows of a substochastic matrix Q

// Solves A x = rhs exactly by Gaussian elimination; AnalysisError when A is singular.
std::vector<mpq_class> solve_dense(std::vector<std::vector<mpq_class>> A, std::vector<mpq_class> rhs);

// The least non-negative solution of x = Q x + b (Q, b >= 0): 0 on the states that cannot reach
// one with b > 0, (I - Q_R) x_R = b_R on the others; LimitError past max_unknowns unknowns.
std::vector<mpq_class> least_fixed_point(const Rows& Q, const std::vector<mpq_class>& b, std::size_t max_unknowns);

}  // namespace mrsc::test
