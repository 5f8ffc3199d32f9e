// Input validation and residuals of (I − Q) x = b, written once for double and for mpq_class.
// See SystemChecks.hpp.
#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace mrsc::solver {

namespace {

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
std::string number_text(const mpq_class& v) { return v.get_str(); }

// Why an entry of Q or exit is not a probability-like number, or nullopt.
std::optional<std::string> entry_problem(double v) {
  if (!std::isfinite(v)) return "is not finite (" + number_text(v) + ")";
  if (v < 0) return "is negative (" + number_text(v) + ")";
  return std::nullopt;
}
std::optional<std::string> entry_problem(const mpq_class& v) {
  if (sgn(v.get_den()) <= 0) return "has a denominator that is not positive";
  if (gcd(v.get_num(), v.get_den()) != 1) return "is not in canonical form (call canonicalize())";
  if (sgn(v) < 0) return "is negative (" + number_text(v) + ")";
  return std::nullopt;
}
std::optional<std::string> rhs_problem(double v) {
  if (!std::isfinite(v)) return "is not finite (" + number_text(v) + ")";
  return std::nullopt;
}
std::optional<std::string> rhs_problem(const mpq_class& v) {
  if (sgn(v.get_den()) <= 0) return "has a denominator that is not positive";
  if (gcd(v.get_num(), v.get_den()) != 1) return "is not in canonical form (call canonicalize())";
  return std::nullopt;
}

// Cheap tests in front of the ones that explain (a million entries are checked per solve; the sentence
// is only built for the one that fails).
bool plain_entry(double v) { return v >= 0 && v <= std::numeric_limits<double>::max(); }
bool plain_entry(const mpq_class& v) { return !entry_problem(v); }
bool plain_rhs(double v) { return std::isfinite(v); }
bool plain_rhs(const mpq_class& v) { return !rhs_problem(v); }

double magnitude(double v) { return std::fabs(v); }
mpq_class magnitude(const mpq_class& v) { return abs(v); }

// The arrays of a matrix: sizes that fit, offsets from 0 rising to the number of entries. What a view
// (CsrView) takes for granted; the empty default matrix is accepted.
template <class Scalar>
std::optional<std::string> structure_problem(const CsrMatrix<Scalar>& Q) {
  const int n = Q.n;
  if (n < 0) return "the matrix has a negative size (" + std::to_string(n) + ")";
  if (n == 0 && Q.row_begin.empty() && Q.col.empty() && Q.val.empty()) return std::nullopt;
  if (Q.row_begin.size() != static_cast<std::size_t>(n) + 1)
    return "row_begin has " + std::to_string(Q.row_begin.size()) + " entries, expected n + 1 = " +
           std::to_string(n + 1);
  if (Q.col.size() != Q.val.size())
    return "col has " + std::to_string(Q.col.size()) + " entries but val has " + std::to_string(Q.val.size());
  if (Q.row_begin[0] != 0) return "row_begin[0] is " + std::to_string(Q.row_begin[0]) + ", expected 0";
  for (int i = 0; i < n; ++i)
    if (Q.row_begin[i + 1] < Q.row_begin[i])
      return "row_begin decreases at row " + std::to_string(i);
  if (Q.row_begin[n] != Q.nonzeros())
    return "row_begin[n] is " + std::to_string(Q.row_begin[n]) + " but there are " +
           std::to_string(Q.nonzeros()) + " entries";
  return std::nullopt;
}

// Every right-hand side of length n with entries rhs_problem accepts.
template <class Scalar>
std::optional<std::string> rhs_columns_problem(int n, const Columns<Scalar>& rhs) {
  for (std::size_t k = 0; k < rhs.size(); ++k) {
    if (rhs[k].size() != static_cast<std::size_t>(n))
      return "right-hand side " + std::to_string(k) + " has " + std::to_string(rhs[k].size()) +
             " entries, expected n = " + std::to_string(n);
    for (int i = 0; i < n; ++i)
      if (!plain_rhs(rhs[k][i]))
        if (auto why = rhs_problem(rhs[k][i]))
          return "right-hand side " + std::to_string(k) + ", entry " + std::to_string(i) + " " + *why;
  }
  return std::nullopt;
}

// Everything else, on a view: offsets, column range, entries, row sums, right-hand sides.
template <class Scalar>
std::optional<std::string> value_problem(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit,
                                         const Columns<Scalar>& rhs, const Scalar& row_sum_tolerance) {
  const int n = Q.n;
  if (n < 0) return "the matrix has a negative size (" + std::to_string(n) + ")";
  if (n == 0 && exit.empty()) {
    // The empty system: accepted as the empty transient set.
    for (std::size_t k = 0; k < rhs.size(); ++k)
      if (!rhs[k].empty()) return "right-hand side " + std::to_string(k) + " is not empty but n = 0";
    return std::nullopt;
  }
  if (n > 0) {
    if (Q.row_begin[0] != 0) return "row_begin[0] is " + std::to_string(Q.row_begin[0]) + ", expected 0";
    for (int i = 0; i < n; ++i)
      if (Q.row_begin[i + 1] < Q.row_begin[i]) return "row_begin decreases at row " + std::to_string(i);
  }
  if (exit.size() != static_cast<std::size_t>(n))
    return "exit has " + std::to_string(exit.size()) + " entries, expected n = " + std::to_string(n);

  for (int i = 0; i < n; ++i) {
    const auto row = [i] { return "row " + std::to_string(i) + " of Q: "; };  // only built for a message
    Scalar sum = exit[i];
    if (!plain_entry(exit[i]))
      if (auto why = entry_problem(exit[i])) return "exit[" + std::to_string(i) + "] " + *why;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      const int j = Q.col[e];
      if (j < 0 || j >= n)
        return row() + "column " + std::to_string(j) + " is outside [0, " + std::to_string(n) + ")";
      if (!plain_entry(Q.val[e]))
        if (auto why = entry_problem(Q.val[e])) return row() + "the entry in column " + std::to_string(j) + " " + *why;
      sum += Q.val[e];
    }
    if (magnitude(Scalar(sum - 1)) > row_sum_tolerance)
      return row() + "the entries plus exit[" + std::to_string(i) + "] sum to " + number_text(sum) +
             ", not 1 (Q must be substochastic with exit_i = 1 - sum_j Q_ij)";
  }

  return rhs_columns_problem(n, rhs);
}

template <class Scalar>
std::optional<std::string> find_problem(const CsrMatrix<Scalar>& Q, const std::vector<Scalar>& exit,
                                        const Columns<Scalar>& rhs, const Scalar& row_sum_tolerance) {
  if (auto problem = structure_problem(Q)) return problem;
  if (Q.n == 0 && Q.row_begin.empty() && !exit.empty())  // the empty matrix with an exit: no offsets
    return "row_begin has 0 entries, expected n + 1 = 1";
  return value_problem(CsrView<Scalar>(Q), exit, rhs, row_sum_tolerance);
}

// R = A X − B (transposed: Aᵀ X − B) for X and B of the same, correct shape.
template <class Scalar>
Columns<Scalar> system_residual(const CsrView<Scalar>& Q, const std::vector<Scalar>& exit,
                                const Columns<Scalar>& X, const Columns<Scalar>& B, bool transposed) {
  const std::vector<Scalar> diag = system_diagonal(Q, exit);
  Columns<Scalar> R(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    const std::vector<Scalar>& x = X[k];
    std::vector<Scalar>& r = R[k];
    r.resize(Q.n);
    for (int i = 0; i < Q.n; ++i) r[i] = diag[i] * x[i] - B[k][i];
    for (int i = 0; i < Q.n; ++i)
      for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
        const int j = Q.col[e];
        if (j == i) continue;
        if (transposed)
          r[j] -= Q.val[e] * x[i];  // (Aᵀ x)_j = A_jj x_j − Σ_{i≠j} Q_ij x_i
        else
          r[i] -= Q.val[e] * x[j];
      }
  }
  return R;
}

template <class Scalar>
bool has_shape(const Columns<Scalar>& X, const Columns<Scalar>& B, int n) {
  if (X.size() != B.size()) return false;
  for (std::size_t k = 0; k < X.size(); ++k)
    if (X[k].size() != static_cast<std::size_t>(n) || B[k].size() != static_cast<std::size_t>(n)) return false;
  return true;
}

}  // namespace

namespace {
// The checks of find_problem for doubles as one tight pass that only answers "all well formed": a
// chain has a million entries, and the pass that explains (find_problem) runs only when this says no.
// With components (Fit), the same pass also makes components_misfit's test of every entry (it goes to
// its own or an earlier component) and find_closed_component's test of every single state (it leaks:
// exit, or an entry out of its component), so that the three checks read the transitions once.
template <bool Fit>
bool plain_pass(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& rhs,
                double row_sum_tolerance, const SccResult* scc, double* diagonal = nullptr) {
  const int n = Q.n;
  if (n <= 0 || Q.row_begin[0] != 0 || exit.size() != static_cast<std::size_t>(n)) return false;
  const std::int64_t* begin = Q.row_begin;
  const int* col = Q.col;
  const double* val = Q.val;
  const int* component = Fit ? scc->component.data() : nullptr;
  const auto columns = static_cast<unsigned>(n);
  const std::int64_t entries = begin[n];
  for (int i = 0; i < n; ++i) {
    // Offsets rising and within the entries before the row is read (a later fall would come too late).
    if (begin[i + 1] < begin[i] || begin[i + 1] > entries || !plain_entry(exit[i])) return false;
    double sum = exit[i];
    bool plain = true;
    if constexpr (Fit) {
      // Summaries of the row instead of a test per entry: the largest entry's bits (as an unsigned
      // integer, at most those of the largest finite double exactly when every entry is finite and
      // >= 0, but for -0.0, which plain_entry takes and this sends to the explaining checks), the
      // largest column, the latest component an entry goes to (zeros included: stricter than
      // components_misfit, which again only costs the explaining checks), and the diagonal
      // exit_i + sum_{j != i} Q_ij, which is 0 exactly when state i has no way out (the entries are
      // >= 0): a closed single state, or a state with no edge inside a component of several (a misfit).
      const int ci = component[i];
      double d = exit[i];
      std::uint64_t largest_bits = 0;
      unsigned last_column = 0;
      int latest = ci;
      for (std::int64_t e = begin[i]; e < begin[i + 1]; ++e) {
        const auto j = static_cast<unsigned>(col[e]);
        const double v = val[e];
        sum += v;
        if (j != static_cast<unsigned>(i)) d += v;
        largest_bits = std::max(largest_bits, std::bit_cast<std::uint64_t>(v));
        last_column = std::max(last_column, j);
        latest = std::max(latest, component[j < columns ? j : 0u]);  // never read out of range
      }
      plain = largest_bits <= std::bit_cast<std::uint64_t>(std::numeric_limits<double>::max()) &&
              last_column < columns && latest <= ci && d != 0;
      if (diagonal) diagonal[i] = d;
    } else {
      for (std::int64_t e = begin[i]; e < begin[i + 1]; ++e) {
        plain &= static_cast<unsigned>(col[e]) < columns && plain_entry(val[e]);
        sum += val[e];
      }
    }
    if (!plain || !(std::fabs(sum - 1) <= row_sum_tolerance)) return false;
  }
  for (const auto& b : rhs) {
    if (b.size() != static_cast<std::size_t>(n)) return false;
    bool finite = true;
    for (double v : b) finite &= plain_rhs(v);
    if (!finite) return false;
  }
  return true;
}

bool plainly_well_formed(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& rhs,
                         double row_sum_tolerance) {
  return plain_pass<false>(Q, exit, rhs, row_sum_tolerance, nullptr);
}
}  // namespace

bool plainly_well_formed_and_fitting(const CsrView<double>& Q, const std::vector<double>& exit,
                                     const Columns<double>& rhs, double row_sum_tolerance, const SccResult& scc,
                                     double* diagonal) {
  if (!(row_sum_tolerance >= 0)) return false;
  return plain_pass<true>(Q, exit, rhs, row_sum_tolerance, &scc, diagonal);
}

std::optional<std::string> find_input_problem(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& rhs, double row_sum_tolerance) {
  if (!(row_sum_tolerance >= 0)) return "the row-sum tolerance must be a number >= 0";
  if (auto problem = structure_problem(Q)) return problem;
  if (Q.n == 0 && Q.row_begin.empty() && !exit.empty()) return "row_begin has 0 entries, expected n + 1 = 1";
  return find_input_problem(CsrView<double>(Q), exit, rhs, row_sum_tolerance);
}

std::optional<std::string> find_input_problem(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& rhs, double row_sum_tolerance) {
  if (!(row_sum_tolerance >= 0)) return "the row-sum tolerance must be a number >= 0";
  if (plainly_well_formed(Q, exit, rhs, row_sum_tolerance)) return std::nullopt;
  return value_problem(Q, exit, rhs, row_sum_tolerance);
}

std::optional<std::string> find_structure_problem(const CsrMatrix<double>& Q) { return structure_problem(Q); }

std::optional<std::string> find_rhs_problem(int n, const Columns<double>& rhs) { return rhs_columns_problem(n, rhs); }

std::optional<std::string> find_input_problem(const CsrMatrix<mpq_class>& Q,
                                              const std::vector<mpq_class>& exit,
                                              const Columns<mpq_class>& rhs, double row_sum_tolerance) {
  if (!(row_sum_tolerance >= 0) || !std::isfinite(row_sum_tolerance))
    return "the row-sum tolerance must be a finite number >= 0";
  return find_problem(Q, exit, rhs, mpq_class(row_sum_tolerance));
}

double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed) {
  std::vector<double> scratch;
  return residual_inf(Q, exit, X, B, transposed, scratch);
}

namespace {

// ‖A X − B‖∞ row by row, each row of Q read once for all columns: r_i = (A_ii x_i − b_i) − Σ_{j≠i} Q_ij x_j,
// with A_ii summed in the same pass. K > 0 columns known at compile time (sums in registers), 0 any.
template <std::size_t K>
double forward_residual(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                        const Columns<double>& B, std::vector<double>& scratch) {
  const std::size_t columns = K > 0 ? K : X.size();
  double fixed[K > 0 ? K : 1];
  scratch.resize(columns);
  double* sums = K > 0 ? fixed : scratch.data();
  std::vector<const double*> x(columns);
  for (std::size_t k = 0; k < columns; ++k) x[k] = X[k].data();
  double worst = 0.0;
  for (int i = 0; i < Q.n; ++i) {
    double d = exit[i];
    for (std::size_t k = 0; k < columns; ++k) sums[k] = 0.0;
    for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
      const int j = Q.col[e];
      if (j == i) continue;
      const double q = Q.val[e];
      d += q;
      for (std::size_t k = 0; k < columns; ++k) sums[k] += q * x[k][j];
    }
    for (std::size_t k = 0; k < columns; ++k) {
      const double r = (d * x[k][i] - B[k][i]) - sums[k];
      if (!std::isfinite(r)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, std::fabs(r));
    }
  }
  return worst;
}

}  // namespace

// The double residual without a matrix of residuals: A X − B row by row (forward_residual); for
// Aᵀ X − B, whose rows gather from every row of Q, one scratch vector per column filled in one pass
// over Q (the same terms as system_residual's, summed in another order).
double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed, std::vector<double>& scratch) {
  return residual_inf(Q, exit, X, B, transposed, scratch, nullptr);
}

double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed, std::vector<double>& scratch,
                    const double* diagonal) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!has_shape(X, B, Q.n)) return kInfinity;
  for (const auto& x : X)
    for (double v : x)
      if (!std::isfinite(v)) return kInfinity;
  const std::size_t columns = X.size();
  const std::size_t n = static_cast<std::size_t>(Q.n);
  if (!transposed) {
    switch (columns) {
      case 1: return forward_residual<1>(Q, exit, X, B, scratch);
      case 3: return forward_residual<3>(Q, exit, X, B, scratch);
      default: return forward_residual<0>(Q, exit, X, B, scratch);
    }
  }
  double worst = 0.0;
  const auto take = [&worst](double v) {
    if (!std::isfinite(v)) worst = kInfinity;
    else worst = std::max(worst, std::fabs(v));
  };
  // One pass over Q: row i gives its diagonal (summed as system_diagonal does) and pushes
  // −Q_ij x_i to every r_j, then adds A_ii x_i − b_i to r_i. With the diagonal given, the row is only
  // the pushes: the one chain of dependent additions in the pass (d) is gone, and the same terms are
  // added to r in the same order, so the value is the same.
  scratch.assign(columns * n, 0.0);
  for (std::size_t k = 0; k < columns; ++k) {  // a column at a time: plain arrays in the inner loop
    double* r = scratch.data() + k * n;
    const double* x = X[k].data();
    const double* b = B[k].data();
    if (diagonal) {
      for (int i = 0; i < Q.n; ++i) {
        const double xi = x[i];
        for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
          const int j = Q.col[e];
          if (j != i) r[j] -= Q.val[e] * xi;
        }
        r[i] += diagonal[i] * xi - b[i];
      }
      continue;
    }
    for (int i = 0; i < Q.n; ++i) {
      double d = exit[i];
      const double xi = x[i];
      for (std::int64_t e = Q.row_begin[i]; e < Q.row_begin[i + 1]; ++e) {
        const int j = Q.col[e];
        if (j == i) continue;
        const double q = Q.val[e];
        d += q;
        r[j] -= q * xi;
      }
      r[i] += d * xi - b[i];
    }
  }
  for (double v : scratch) take(v);
  return worst;
}

mpq_class residual_inf(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                       const Columns<mpq_class>& X, const Columns<mpq_class>& B, bool transposed) {
  if (!has_shape(X, B, Q.n)) return mpq_class(-1);
  mpq_class worst = 0;
  for (const auto& r : system_residual(CsrView<mpq_class>(Q), exit, X, B, transposed))
    for (const mpq_class& v : r)
      if (abs(v) > worst) worst = abs(v);
  return worst;
}

}  // namespace mrsc::solver
