// The brute-force evaluators' exact linear algebra (RationalSystems.hpp).
#include "support/RationalSystems.hpp"

#include "mrsc/model/Errors.hpp"

#include <deque>
#include <string>
#include <utility>

namespace mrsc::test {

// Solves A x = rhs exactly by Gaussian elimination (first non-zero pivot; exact arithmetic needs no
// more). Zero entries are skipped, so a block-triangular A costs little.
std::vector<mpq_class> solve_dense(std::vector<std::vector<mpq_class>> A, std::vector<mpq_class> rhs) {
  const std::size_t n = rhs.size();
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t pivot = j;
    while (pivot < n && sgn(A[pivot][j]) == 0) ++pivot;
    if (pivot == n) throw AnalysisError("brute force: singular linear system (an infinite expectation?)");
    std::swap(A[pivot], A[j]);
    std::swap(rhs[pivot], rhs[j]);
    for (std::size_t i = j + 1; i < n; ++i) {
      if (sgn(A[i][j]) == 0) continue;
      const mpq_class f = A[i][j] / A[j][j];
      for (std::size_t k = j; k < n; ++k)
        if (sgn(A[j][k]) != 0) A[i][k] -= f * A[j][k];
      rhs[i] -= f * rhs[j];
    }
  }
  std::vector<mpq_class> x(n);
  for (std::size_t j = n; j-- > 0;) {
    mpq_class v = rhs[j];
    for (std::size_t k = j + 1; k < n; ++k)
      if (sgn(A[j][k]) != 0) v -= A[j][k] * x[k];
    x[j] = v / A[j][j];
  }
  return x;
}

// The least non-negative solution of x = Q x + b (Q, b ≥ 0), that is x = Σₙ Qⁿ b: a probability of
// eventually hitting an event (b = its one-round probability), or an expected total reward.
// x is 0 exactly on the states that cannot reach a state with b > 0 (graph search). On the others,
// R, it is the solution of (I − Q_R) x_R = b_R, non-singular when from every state of R the chain
// leaves R or ends with positive probability; singular (an infinite expectation) is an AnalysisError.
std::vector<mpq_class> least_fixed_point(const Rows& Q, const std::vector<mpq_class>& b, std::size_t max_unknowns) {
  const std::size_t n = b.size();
  std::vector<std::vector<std::size_t>> predecessors(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& [j, p] : Q[i])
      if (sgn(p) > 0) predecessors[j].push_back(i);
  std::vector<char> in_R(n, 0);
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (sgn(b[i]) > 0) in_R[i] = 1, queue.push_back(i);
  while (!queue.empty()) {
    std::size_t j = queue.front();
    queue.pop_front();
    for (std::size_t i : predecessors[j])
      if (!in_R[i]) in_R[i] = 1, queue.push_back(i);
  }
  std::vector<std::size_t> R, position(n, n);
  for (std::size_t i = 0; i < n; ++i)
    if (in_R[i]) position[i] = R.size(), R.push_back(i);
  if (R.size() > max_unknowns)
    throw LimitError("brute force: a linear system of " + std::to_string(R.size()) + " unknowns exceeds the limit of " +
                     std::to_string(max_unknowns));
  std::vector<std::vector<mpq_class>> A(R.size(), std::vector<mpq_class>(R.size()));
  std::vector<mpq_class> rhs(R.size());
  for (std::size_t a = 0; a < R.size(); ++a) {
    A[a][a] = 1;
    rhs[a] = b[R[a]];
    for (const auto& [j, p] : Q[R[a]])
      if (position[j] != n) A[a][position[j]] -= p;  // transitions out of R contribute x = 0
  }
  std::vector<mpq_class> xR = solve_dense(std::move(A), std::move(rhs));
  std::vector<mpq_class> x(n);
  for (std::size_t a = 0; a < R.size(); ++a) x[R[a]] = xR[a];
  return x;
}

}  // namespace mrsc::test
