// Monte Carlo curves of a population world (Figs. 5.12-5.14): per round, the mean and spread of
// each role's share with a confidence band, and the fraction of trials that reached each task state.
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mrsc::mc {

struct CurveOptions {
  std::uint64_t trials = 1000;
  std::uint64_t seed = 1;
  int threads = 0;         // 0: every hardware thread
  long rounds = 100;       // t = 0..rounds
  double confidence = 0.95;
};

struct McCurves {
  long rounds = 0;
  std::uint64_t trials = 0;
  std::uint64_t seed = 0;
  int threads = 0;
  double confidence = 0.0;
  std::vector<std::string> roles;
  std::vector<std::vector<double>> share_mean, share_sd;  // [role][t] over the trials
  std::vector<std::vector<double>> share_half_width;      // [role][t]: of the mean's normal interval
  std::vector<std::vector<std::uint64_t>> reached;        // [task state][t]: trials that reached it by round t
  std::vector<std::uint64_t> success, failure;            // [t]: trials ended that way within t rounds
  double seconds = 0.0;
  std::uint64_t robot_rounds = 0;
};

// Runs `trials` trials of `rounds` rounds each. The robots keep working after the task's verdict
// (docs/semantics.md, "Curves over time"); reach, success and failure are the task's. Every count is
// an integer summed over blocks of trials whose streams depend on (seed, trial) only, so the result
// is bit-identical for any number of threads. Population worlds only (InputError otherwise).
McCurves simulate_curves(const Model& model, const CurveOptions& options);

}  // namespace mrsc::mc
