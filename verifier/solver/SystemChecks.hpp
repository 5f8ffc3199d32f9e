// The checks around every solve: is (Q, exit, right-hand sides) a well-formed system, and how large
// is the residual of an answer. Shared by all backends so that they accept and reject the same input.
#pragma once

#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SparseSystem.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace mrsc::solver {

// nullopt when the system is well formed, else one sentence naming the first problem: the CSR
// structure (row_begin of size n + 1, non-decreasing from 0 to col.size() == val.size()), column
// indices in [0, n), entries and exit finite and ≥ 0 (rationals with positive denominators, in
// canonical form), |Σ_j Q_ij + exit_i − 1| ≤ row_sum_tolerance for every row, and every right-hand
// side of length n with finite entries. Linear in the size of the input.
std::optional<std::string> find_input_problem(const CsrMatrix<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& rhs, double row_sum_tolerance);
// The same of a view, whose arrays have the sizes its n and offsets say (CsrView): everything but
// those sizes is checked.
std::optional<std::string> find_input_problem(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& rhs, double row_sum_tolerance);
// One pass over Q that says true only when find_input_problem(Q, exit, rhs, row_sum_tolerance) finds
// nothing, every entry Q_ij != 0 goes to i's own or an earlier component of scc (the edge test of
// components_misfit) and no component of one state is closed (find_closed_component); false when any
// of them fails, and then those checks, run one by one, say which. scc must have passed
// components_listing_misfit (Components.hpp). What analyze's check of a chain runs (SolveSteps.cpp).
// With diagonal not null (n entries), the pass also writes A_ii = exit_i + Σ_{j≠i} Q_ij there, summed
// as system_diagonal does (SparseSystem.hpp), so bit for bit its value; complete only when it says true.
bool plainly_well_formed_and_fitting(const CsrView<double>& Q, const std::vector<double>& exit,
                                     const Columns<double>& rhs, double row_sum_tolerance, const SccResult& scc,
                                     double* diagonal = nullptr);
// Only the sizes and offsets of Q's arrays, the part a view takes for granted: nullopt when Q can be
// viewed (CsrView), else find_input_problem's sentence about them.
std::optional<std::string> find_structure_problem(const CsrMatrix<double>& Q);
// Only the right-hand sides: each of length n with finite entries (find_input_problem's sentence),
// for a system whose Q and exit were checked already (CheckedSystem, SolveSteps.hpp).
std::optional<std::string> find_rhs_problem(int n, const Columns<double>& rhs);
// The row sums are checked in exact arithmetic against the exact value of row_sum_tolerance.
std::optional<std::string> find_input_problem(const CsrMatrix<mpq_class>& Q,
                                              const std::vector<mpq_class>& exit,
                                              const Columns<mpq_class>& rhs, double row_sum_tolerance);

// ‖A X − B‖∞ over all columns (transposed: ‖Aᵀ X − B‖∞), A = I − Q with the diagonal of
// SparseSystem.hpp; +infinity when X has the wrong shape or a value that is not finite.
double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed);
// The same value, with the storage it needs in scratch (kept by a caller that measures many solves).
double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed, std::vector<double>& scratch);
// The same value again, with A's diagonal known (system_diagonal's values, as a CheckedSystem keeps
// them; null: summed here): transposed, each row of Q is then a scatter without a chain of additions.
double residual_inf(const CsrView<double>& Q, const std::vector<double>& exit, const Columns<double>& X,
                    const Columns<double>& B, bool transposed, std::vector<double>& scratch,
                    const double* diagonal);
// The same in exact arithmetic: 0 exactly when X solves the system exactly; -1 for a wrong shape.
mpq_class residual_inf(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit,
                       const Columns<mpq_class>& X, const Columns<mpq_class>& B, bool transposed);

}  // namespace mrsc::solver
