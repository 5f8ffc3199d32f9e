// A small diagonal block of I − Q (a strongly connected component of at most kDenseLimit states) solved
// by dense LU with partial pivoting (Eigen): the only file pair that sees Eigen's dense solvers.
#pragma once

#include "mrsc/verifier/solver/SolveResult.hpp"

#include <memory>
#include <string>

namespace mrsc::solver {

// The largest component solved densely. Below it an m×m LU (m³/3 flops, no allocation, the matrix in
// cache) beats a sparse LU's symbolic analysis by a factor of ten or more (UMFPACK: ~40 µs for 20
// states, Eigen ~2 µs); above it fill-in and m³ make the sparse LU the better choice.
inline constexpr int kDenseLimit = 64;

// One reusable dense block: fill it (clear, add entries, set right-hand sides), factorize, solve. The
// storage is fixed at kDenseLimit², so nothing is allocated per component.
class DenseBlock {
public:
  DenseBlock();
  ~DenseBlock();
  DenseBlock(const DenseBlock&) = delete;
  DenseBlock& operator=(const DenseBlock&) = delete;

  // An m×m zero matrix (1 ≤ m ≤ kDenseLimit) and `columns` zero right-hand sides of length m.
  void clear(int m, int columns);
  double& at(int row, int col);          // the matrix entry, to add to
  double& rhs(int row, int column);      // the right-hand side entry, replaced by the solution
  // Factorizes the matrix and overwrites the right-hand sides with the solution. Singular (with why)
  // when a pivot is 0 or not finite; the caller's residual check judges everything else.
  SolveStatus solve(std::string& why);

private:
  struct Storage;
  std::unique_ptr<Storage> storage_;
};

}  // namespace mrsc::solver
