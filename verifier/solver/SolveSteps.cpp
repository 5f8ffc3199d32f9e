// Input check, closed-class test and residual verdict, shared by the double backends.
// See SolveSteps.hpp.
#include "mrsc/verifier/solver/SolveSteps.hpp"

#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrsc::solver {

namespace {

SolveResult refused(SolveStatus status, std::string why, Columns<double>& X) {
  X.clear();
  return SolveResult{status, 0.0, 0, std::move(why)};
}

std::optional<SolveResult> residual_limit_problem(const SolverOptions& options, Columns<double>& X) {
  if (!(options.residual_limit >= 0))
    return refused(SolveStatus::InvalidInput, "the residual limit must be a number >= 0", X);
  return std::nullopt;
}

// The closed-class test on components known to be Q's.
std::optional<SolveResult> closed_class_problem(const CsrView<double>& Q, const std::vector<double>& exit,
                                                const SccResult& scc, Columns<double>& X, int min_size = 1) {
  if (const int c = find_closed_component(Q, exit, scc, min_size); c >= 0)
    return refused(SolveStatus::Singular,
                   "I - Q is singular: " + describe_component(scc, c) +
                       " never leave (exit 0 and no transition out): a closed class, not transient",
                   X);
  return std::nullopt;
}

}  // namespace

namespace {

// check_before_solve, and with diagonal not null A's diagonal into it (check_system's).
std::optional<SolveResult> check_input(const CsrView<double>& Q, const std::vector<double>& exit,
                                       const Columns<double>& B, const SolverOptions& options,
                                       const SccResult* given, SolveComponents& components, Columns<double>& X,
                                       std::vector<double>* diagonal) {
  if (auto problem = residual_limit_problem(options, X)) return problem;
  // Components given (analyze's): the input check, the components' test of every entry and the
  // closed-class test of every single state in one pass over Q, which only says yes or no; the
  // search inside larger components and their closed-class test after it. Only when something fails
  // do the checks below run one by one, in their order, to say what (the same sentence either way).
  if (diagonal) diagonal->resize(static_cast<std::size_t>(std::max(Q.n, 0)));
  if (given && !components_listing_misfit(Q.n, *given) &&
      plainly_well_formed_and_fitting(Q, exit, B, options.row_sum_tolerance, *given,
                                      diagonal ? diagonal->data() : nullptr) &&
      !components_connectivity_misfit(Q, *given)) {
    components.used = given;
    return closed_class_problem(Q, exit, *given, X, 2);  // the single states passed in the pass
  }
  if (auto problem = find_input_problem(Q, exit, B, options.row_sum_tolerance))
    return refused(SolveStatus::InvalidInput, *problem, X);
  // Any successors-first numbering serves the sweep and the closed-class test: a chain already in
  // topological order is recognised by one look at its columns, without a search.
  if (given) {
    if (auto misfit = components_misfit(Q, *given))
      return refused(SolveStatus::InvalidInput, "the components given are wrong: " + *misfit, X);
    components.used = given;
  } else {
    solve_order_components(Q, components.found, components.workspace);
    components.used = &components.found;
  }
  // Passed by the explaining checks (the one pass said no to something they take, such as -0.0):
  // the diagonal summed on its own.
  if (diagonal) *diagonal = system_diagonal(Q, exit);
  return closed_class_problem(Q, exit, *components.used, X);
}

}  // namespace

std::optional<SolveResult> check_before_solve(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& B, const SolverOptions& options,
                                              const SccResult* given, SolveComponents& components,
                                              Columns<double>& X) {
  return check_input(Q, exit, B, options, given, components, X, nullptr);
}

std::variant<CheckedSystem, SolveResult> check_system(const CsrView<double>& Q, const std::vector<double>& exit,
                                                      const SccResult& components, const SolverOptions& options) {
  SolveComponents used;
  Columns<double> none;
  std::vector<double> diagonal;
  if (auto problem = check_input(Q, exit, Columns<double>{}, options, &components, used, none, &diagonal))
    return *problem;
  return CheckedSystem(Q, exit, components, std::move(diagonal));
}

std::optional<SolveResult> check_before_solve(const CheckedSystem& system, const Columns<double>& B,
                                              const SolverOptions& options, SolveComponents& components,
                                              Columns<double>& X) {
  if (auto problem = residual_limit_problem(options, X)) return problem;
  if (auto problem = find_rhs_problem(system.Q().n, B)) return refused(SolveStatus::InvalidInput, *problem, X);
  components.used = &system.components();
  return std::nullopt;
}

SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options) {
  std::vector<double> scratch;
  return finish_solve(status, std::move(detail), iterations, Q, exit, B, X, transposed, options, scratch);
}

SolveResult finish_solve(SolveStatus status, std::string detail, long iterations, const CsrView<double>& Q,
                         const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                         bool transposed, const SolverOptions& options, std::vector<double>& scratch,
                         const double* diagonal) {
  if (status == SolveStatus::Singular || status == SolveStatus::InvalidInput) {
    X.clear();
    return SolveResult{status, 0.0, iterations, std::move(detail)};
  }
  return finish_measured_solve(status, std::move(detail), iterations,
                               residual_inf(Q, exit, X, B, transposed, scratch, diagonal), options);
}

SolveResult finish_measured_solve(SolveStatus status, std::string detail, long iterations, double residual,
                                  const SolverOptions& options) {
  SolveResult result{status, residual, iterations, std::move(detail)};
  if (status == SolveStatus::Converged && !(result.residual <= options.residual_limit)) {
    char text[160];
    std::snprintf(text, sizeof text, "residual %.3g exceeds the limit %.3g", result.residual,
                  options.residual_limit);
    result.status = SolveStatus::ResidualTooLarge;
    result.detail = result.detail.empty() ? text : result.detail + "; " + text;
  }
  return result;
}

}  // namespace mrsc::solver
