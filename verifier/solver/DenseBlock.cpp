// Dense partial-pivoting LU of one small component with Eigen, into storage fixed at kDenseLimit².
// See DenseBlock.hpp.
#include "mrsc/verifier/solver/DenseBlock.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace mrsc::solver {

namespace {
// Column-major with a compile-time maximum size: Eigen keeps the entries inline, no heap per block.
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kDenseLimit, kDenseLimit>;
}  // namespace

struct DenseBlock::Storage {
  Matrix A;
  int columns = 0;
  std::vector<double> rhs, solution;  // m × columns, column-major; they only grow
  Eigen::PartialPivLU<Matrix> lu{kDenseLimit};
};

DenseBlock::DenseBlock() : storage_(std::make_unique<Storage>()) {}
DenseBlock::~DenseBlock() = default;

void DenseBlock::clear(int m, int columns) {
  Storage& s = *storage_;
  s.A.setZero(m, m);
  s.columns = columns;
  s.rhs.assign(static_cast<std::size_t>(m) * static_cast<std::size_t>(columns), 0.0);
  s.solution.resize(s.rhs.size());
}

double& DenseBlock::at(int row, int col) { return storage_->A(row, col); }
double& DenseBlock::rhs(int row, int column) {
  return storage_->rhs[static_cast<std::size_t>(column) * static_cast<std::size_t>(storage_->A.rows()) +
                       static_cast<std::size_t>(row)];
}

SolveStatus DenseBlock::solve(std::string& why) {
  Storage& s = *storage_;
  s.lu.compute(s.A);
  // Partial pivoting never stops at a zero pivot; it divides by it. Every pivot is looked at instead.
  const auto pivots = s.lu.matrixLU().diagonal();
  for (Eigen::Index k = 0; k < pivots.size(); ++k)
    if (pivots[k] == 0.0 || !std::isfinite(pivots[k])) {
      why = "dense LU found a zero pivot on a component of " + std::to_string(s.A.rows()) + " states";
      return SolveStatus::Singular;
    }
  const Eigen::Index m = s.A.rows();
  const Eigen::Map<const Eigen::MatrixXd> b(s.rhs.data(), m, s.columns);
  Eigen::Map<Eigen::MatrixXd> x(s.solution.data(), m, s.columns);
  x = s.lu.solve(b);
  s.rhs.swap(s.solution);
  return SolveStatus::Converged;
}

}  // namespace mrsc::solver
