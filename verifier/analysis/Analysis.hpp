// `mrsc analyze`: exact success/failure/stuck probabilities, per-terminal and per-state reach,
// expected rounds and horizon probabilities from the compiled chain (docs/exact-analysis.md).
#pragma once

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/model/Underflow.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct AnalysisOptions {
  solver::SolverOptions solver;   // --solver and its limits; rational builds the chain in rationals
  BuildOptions build;             // --max-states
  std::optional<long> horizon;    // --horizon K: P(success/failure within K rounds)
};

// A value both as a double and, from the rational solver, exactly.
struct Number {
  double value = 0.0;
  std::optional<mpq_class> exact;
};

struct AnalysisResult {
  int robots = 0;
  Number p_success, p_failure, p_stuck;
  std::vector<std::pair<StateId, Number>> terminal;  // P(the trial ends in terminal t), file order
  std::vector<Number> reach;                         // per task state: P(the task reaches it)
  std::optional<Number> expected_rounds;             // E[rounds], absent when P(stuck) > 0 (infinite)
  std::optional<Number> expected_rounds_success;     // E[rounds | success], absent when P(success) = 0
  struct Horizon {
    long rounds = 0;
    Number p_success, p_failure;  // within that many rounds
    // The iteration stops early once the probability of still running is below 1e-16: later rounds
    // can add at most `bound` to either value (and `bound` is reported, never hidden).
    long iterated = 0;
    double bound = 0.0;
  };
  std::optional<Horizon> horizon;

  int states = 0;                 // transient chain states
  std::int64_t transitions = 0;   // transient-to-transient transitions
  int stuck_states = 0;           // chain states from which neither success nor failure is reachable
  // Doubles only: some probability fell below the smallest normal double (about 2e-308) while the
  // chain was built or solved, or the model itself states one (tiny_probability), so values that
  // small are 0 or imprecise (--solver rational is exact).
  bool underflow = false;
  std::optional<TinyProbability> tiny_probability;  // doubles only: the first one the model states
  bool lumped = false;            // some internal states were counted together (IStateLumping.hpp)
  std::string solver;
  double residual = 0.0;          // largest ‖A x − b‖∞ over the solves (0 and exact for rational)
  bool exact = false;
  double build_seconds = 0.0, solve_seconds = 0.0;
  KernelStats kernel;
};

// Builds the chain of the model (model.robots robots) and solves it. Throws InputError (no controller;
// inexact distributions for the rational solver), LimitError (--max-states), AnalysisError (a solve
// that did not converge, a residual above the limit, a failed consistency check).
AnalysisResult analyze(const Model& model, const AnalysisOptions& options);

// The rational solver needs every distribution of the file to be exact: observation sums <= 1 and
// outcome sums = 1 with no tolerance. Throws InputError naming the first that is not.
void require_exact_distributions(const Model& model);
// The same test without throwing: the error require_exact_distributions() would throw, or nothing.
std::optional<InputError> inexact_distribution(const Model& model);

}  // namespace mrsc
