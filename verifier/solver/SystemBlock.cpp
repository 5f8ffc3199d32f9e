// Extraction of a diagonal block of I − Q in sorted CSR form, for double and mpq_class.
// See SystemBlock.hpp.
#include "mrsc/verifier/solver/SystemBlock.hpp"

#include <algorithm>
#include <utility>

namespace mrsc::solver {

template <class Scalar>
CsrMatrix<Scalar> system_block(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit,
                               std::span<const int> states, std::vector<int>& local) {
  const int m = static_cast<int>(states.size());
  for (int li = 0; li < m; ++li) local[states[li]] = li;

  CsrMatrix<Scalar> A;
  A.n = m;
  A.row_begin.reserve(m + 1);
  A.row_begin.push_back(0);
  std::vector<std::pair<int, Scalar>> row;
  for (int li = 0; li < m; ++li) {
    const int i = states[li];
    row.clear();
    row.emplace_back(li, system_diagonal(Q, exit, i));
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      const int lj = local[Q.col[e]];
      if (lj >= 0 && lj != li) row.emplace_back(lj, -Q.val[e]);
    }
    std::stable_sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < row.size();) {
      const int lj = row[k].first;
      Scalar sum = row[k].second;
      for (++k; k < row.size() && row[k].first == lj; ++k) sum += row[k].second;
      if (lj == li || sum != 0) {
        A.col.push_back(lj);
        A.val.push_back(std::move(sum));
      }
    }
    A.row_begin.push_back(A.nonzeros());
  }

  for (int i : states) local[i] = -1;
  return A;
}

template CsrMatrix<double> system_block(const CsrView<double>&, const std::vector<double>&,
                                        std::span<const int>, std::vector<int>&);
template CsrMatrix<mpq_class> system_block(const CsrView<mpq_class>&, const std::vector<mpq_class>&,
                                           std::span<const int>, std::vector<int>&);

}  // namespace mrsc::solver
