// `mrsc query`: properties (Property.hpp) evaluated on the moment chain of the model, from the initial
// moment, with the solvers and residual checks of analyze (docs/exact-analysis.md, "Properties").
#pragma once

#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/MomentChain.hpp"
#include "mrsc/verifier/analysis/Property.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct PropertyValue {
  Number value;                 // the probability, or the expected rounds when finite
  bool infinite = false;        // R: the target is missed with positive probability (PRISM: Infinity)
  bool by_graph = false;        // exactly 0 or 1 by graph search alone, whatever the number type
  std::optional<bool> verdict;  // P~b and R~b: whether the bound holds
};

struct QueryOptions {
  solver::SolverOptions solver;  // rational: the chain in exact rationals, every value a fraction
  BuildOptions build;            // moves are always tracked; lumping is off when a property counts robots
};

struct QueryResult {
  std::vector<PropertyValue> values;  // one per property, in order
  int states = 0;                     // chain states (round starts)
  int moments = 0;                    // states of the moment chain
  bool lumped = false;                // some internal states were counted together
  bool per_istate = false;            // lumping was turned off because a property counts robots
  std::string solver;
  double residual = 0.0;              // largest ‖A x − b‖∞ of the solves (0 and exact for rational)
  bool exact = false;
  // Doubles only, as AnalysisResult's: some probability fell below the smallest normal double (about
  // 2e-308) while the chain was built or checked, or the model states one (tiny_probability).
  bool underflow = false;
  std::optional<TinyProbability> tiny_probability;
  double build_seconds = 0.0, check_seconds = 0.0;
};

// How far from its bound a double value must be for a verdict: closer, the verdict is refused
// (AnalysisError: --solver rational decides it exactly).
inline constexpr double kVerdictMargin = 1e-9;

// Builds the chain of the model with its moves tracked (per internal state when a property counts
// robots), its moment chain, and checks each property, which must be bound to the model. Throws
// InputError (inexact distributions for --solver rational), LimitError, AnalysisError (a solve that
// fails its checks; a verdict too close to call in doubles).
QueryResult query(const Model& model, const std::vector<Property>& properties, const QueryOptions& options);

// One property on a chain and its moment chain already built; `residual` is raised to the largest
// residual of its solves. For tests and for query().
template <class Scalar>
PropertyValue check_property(const AbsorbingChain<Scalar>& chain, const MomentChain<Scalar>& moments, const Property& property,
                             const solver::SolverOptions& options, double& residual);

}  // namespace mrsc
