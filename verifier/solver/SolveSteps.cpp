// Input check, closed-class test and residual verdict, shared by the double backends.
// See SolveSteps.hpp.
#include "mrsc/verifier/solver/SolveSteps.hpp"

#include "mrsc/verifier/solver/SystemChecks.hpp"

#include <cmath>
#include <cstdio>

namespace mrsc::solver {

std::optional<SolveResult> check_before_solve(const CsrView<double>& Q, const std::vector<double>& exit,
                                              const Columns<double>& B, const SolverOptions& options,
                                              const SccResult* given, SolveComponents& components,
                                              Columns<double>& X) {
  if (!(options.residual_limit >= 0)) {
    X.clear();
    return SolveResult{SolveStatus::InvalidInput, 0.0, 0, "the residual limit must be a number >= 0"};
  }
  if (auto problem = find_input_problem(Q, exit, B, options.row_sum_tolerance)) {
    X.clear();
    return SolveResult{SolveStatus::InvalidInput, 0.0, 0, *problem};
  }
  // Any successors-first numbering serves the sweep and the closed-class test: a chain already in
  // topological order is recognised by one look at its columns, without a search.
  if (given) {
    if (auto misfit = components_misfit(Q, *given)) {
      X.clear();
      return SolveResult{SolveStatus::InvalidInput, 0.0, 0, "the components given are wrong: " + *misfit};
    }
    components.used = given;
  } else {
    solve_order_components(Q, components.found, components.workspace);
    components.used = &components.found;
  }
  const SccResult& scc = *components.used;
  if (const int c = find_closed_component(Q, exit, scc); c >= 0) {
    X.clear();
    return SolveResult{SolveStatus::Singular, 0.0, 0,
                       "I - Q is singular: " + describe_component(scc, c) +
                           " never leave (exit 0 and no transition out): a closed class, not transient"};
  }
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
                         bool transposed, const SolverOptions& options, std::vector<double>& scratch) {
  SolveResult result{status, 0.0, iterations, std::move(detail)};
  if (status == SolveStatus::Singular || status == SolveStatus::InvalidInput) {
    X.clear();
    return result;
  }
  result.residual = residual_inf(Q, exit, X, B, transposed, scratch);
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
