// Random test systems and the dense reference solve. See RandomSystems.hpp.
// Weights are drawn first and normalised per row, so Σ_j Q_ij + exit_i = 1 up to rounding.
#include "RandomSystems.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

namespace mrsc::solver::testing {

TestSystem random_system(int n, int block, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);

  TestSystem system;
  system.Q.n = n;
  system.Q.row_begin.push_back(0);
  system.exit.resize(n);
  for (int i = 0; i < n; ++i) {
    const int first = i / block * block;
    const int size = std::min(block, n - first);
    std::map<int, double> row;  // column → weight
    if (coin(rng) < 0.5) row[i] = 4.0 * weight(rng);  // a self-loop, often heavy (a robot waiting)
    if (size > 1) {
      row[first + (i - first + 1) % size] += weight(rng);  // the ring keeps the block strongly connected
      for (int chord = 0; chord < 2; ++chord)
        row[first + static_cast<int>(coin(rng) * size) % size] += weight(rng);
    }
    const int later = first + size;
    if (later < n)
      for (int edge = 0; edge < 2; ++edge) {
        const int span = std::min(n - later, 3 * block);
        row[later + static_cast<int>(coin(rng) * span) % span] += weight(rng);
      }
    // Exit mass on most states; always where nothing leads onwards, so that no block is closed.
    double exit_weight = coin(rng) < 0.7 || later >= n ? weight(rng) : 0.0;
    if (later >= n && i == n - 1) exit_weight += 0.5;
    double total = exit_weight;
    for (const auto& [j, w] : row) total += w;
    for (const auto& [j, w] : row) {
      system.Q.col.push_back(j);
      system.Q.val.push_back(w / total);
    }
    system.exit[i] = exit_weight / total;
    system.Q.row_begin.push_back(system.Q.nonzeros());
  }
  return system;
}

TestSystem random_blocks(const std::vector<int>& sizes, std::uint64_t seed, std::uint64_t pattern_seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  int n = 0;
  for (int size : sizes) n += size;

  TestSystem system;
  system.Q.n = n;
  system.Q.row_begin.push_back(0);
  system.exit.resize(n);
  int first = 0;
  for (int size : sizes) {
    std::mt19937_64 shape(pattern_seed + static_cast<std::uint64_t>(size));  // the same for equal sizes
    std::uniform_int_distribution<int> member(0, size - 1);
    const int later = first + size;
    for (int i = first; i < later; ++i) {
      std::vector<std::pair<int, double>> row;  // in entry order; repeated columns on purpose
      if (shape() % 2 == 0) row.emplace_back(i, 4.0 * weight(rng));  // a self-loop
      if (size > 1) {
        row.emplace_back(first + (i - first + 1) % size, weight(rng));  // the ring
        for (int chord = 0; chord < 2; ++chord) row.emplace_back(first + member(shape), weight(rng));
      }
      for (int edge = 0; edge < 2; ++edge) {  // drawn also where unused, so that the pattern repeats
        const auto draw = shape();
        const double w = weight(rng);
        if (later < n) row.emplace_back(later + static_cast<int>(draw % static_cast<unsigned>(std::min(n - later, 130))), w);
      }
      double exit_weight = coin(rng) < 0.7 || later >= n ? weight(rng) : 0.0;
      if (i == n - 1) exit_weight += 0.5;
      double total = exit_weight;
      for (const auto& entry : row) total += entry.second;
      for (const auto& [j, w] : row) {
        system.Q.col.push_back(j);
        system.Q.val.push_back(w / total);
      }
      system.exit[i] = exit_weight / total;
      system.Q.row_begin.push_back(system.Q.nonzeros());
    }
    first = later;
  }
  return system;
}

Columns<double> test_columns(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  Columns<double> B(3, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) {
    B[0][i] = 1.0;
    B[1][i] = value(rng);
  }
  if (n > 0) B[2][0] = 1.0;
  return B;
}

Columns<double> dense_reference(const TestSystem& system, const Columns<double>& B, bool transposed) {
  const int n = system.Q.n;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (std::int64_t e = system.Q.row_begin[i]; e < system.Q.row_begin[i + 1]; ++e)
      A(i, system.Q.col[e]) -= system.Q.val[e];
  if (transposed) A.transposeInPlace();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  Columns<double> X;
  for (const auto& b : B) {
    const Eigen::VectorXd x = lu.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), n));
    X.emplace_back(x.data(), x.data() + n);
  }
  return X;
}

double relative_difference(const Columns<double>& a, const Columns<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a[r].size() != b[r].size()) return std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a[r].size(); ++i) {
      const double d = std::fabs(a[r][i] - b[r][i]) / std::max(1.0, std::fabs(b[r][i]));
      if (!(d <= worst)) worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
    }
  }
  return worst;
}

}  // namespace mrsc::solver::testing
