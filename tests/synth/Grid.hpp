// The grid search the gradient optimizer is checked against (tests/synth/gradient*_test.cpp): the best
// objective over a grid of a two-parameter model, and the checks that the optimizer reaches it.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/synth/Objective.hpp"

namespace mrsc::test {

struct GridBest {
  double fitness = -1e300;  // Deb's rule: the objective when feasible, else -violation
  double a = 0, b = 0;      // where
};

// Over the (steps + 1)^2 points of [lower, 1]^2 for the two method-1 rules of the model.
GridBest grid_search(const Model& world, const synth::Objective& objective, int steps, double lower);

// The objective of a written controller by the exact analysis, -1 when it breaks the constraint.
double objective_fitness(const Model& model, const synth::Objective& objective);

// Runs the gradient optimizer with P(success), P(success within 8 rounds) and P(success) subject to
// E[rounds] <= 6, and CHECKs each result against the grid's best (steps per axis).
void check_against_grid(const Model& world, int steps);

}  // namespace mrsc::test
