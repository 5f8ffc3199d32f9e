// `mrsc sweep`: the exact P(success), P(failure) and E[rounds] of a model at every point of a grid over
// one parameter, for each number of robots asked for (issue 11, item 4), as CSV, JSON and an SVG picture.
#pragma once

#include "mrsc/api/Facade.hpp"

#include <gmpxx.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

// NAME=FROM:TO:STEPS: STEPS equal steps from FROM to TO, so STEPS + 1 points, both ends included; the
// values are exact rationals (0:1:3 gives 0, 1/3, 2/3, 1). NAME is any name set_parameter takes: a
// declared parameter, or a probability of the model by its name ("O(S, x)", "act[2]", ...).
struct SweepGrid {
  std::string parameter;
  mpq_class from, to;
  int steps = 10;
  mpq_class at(int i) const;  // point i, 0 <= i <= steps
};
inline constexpr int kMaxSweepSteps = 100000;
// Parses the text of --param; InputError naming --param and what is expected.
SweepGrid parse_sweep_grid(const std::string& text);

// One process's fixed part of the sweep's jobs when several share it (mpirun -np K mrsc sweep). Job j is
// the j-th point in report order (robots outermost, then the grid) together with, under cell_bounds,
// the cell to its right; process `index` of `count` does the jobs j with j mod count == index, so that
// the large numbers of robots, the expensive jobs, are dealt out to every process (api/SweepShare.hpp
// puts the parts back together).
struct SweepShare {
  int index = 0, count = 1;
  bool mine(std::size_t job) const { return job % static_cast<std::size_t>(count) == static_cast<std::size_t>(index); }
};

struct SweepRequest {
  SweepGrid grid;
  std::vector<long long> robots;  // empty: the file's number
  std::string solver = "topological";
  std::uint64_t max_states = 10'000'000;
  // Threads building and solving each point's chain (AnalyzeRequest::threads; 0 = every hardware
  // thread); the report is the same for any number.
  int threads = 1;
  // --bounds: also bound P(success) soundly over each cell [point i, point i+1] of the grid (analyze
  // --param NAME=LOW:HIGH, verifier/analysis/Bounds.hpp), refined to bound_gap; a declared parameter only.
  bool cell_bounds = false;
  double bound_gap = 1e-3;
  // --time-limit and Ctrl-C, polled between points and inside each analysis; each point done is
  // reported to it as progress ("sweep: 3/21 points").
  const StopCondition* stop = nullptr;
  // Only this share's jobs are done (the report then holds those alone; progress counts them).
  SweepShare share;
  // Called with each job's number before the job starts (the command marks where a failure happened:
  // of several processes that fail, the one that failed at the lowest job reports, as one process would).
  std::function<void(std::size_t job)> on_job;
};

struct SweepPoint {
  long long robots = 0;
  mpq_class value;  // the parameter's value
  Number p_success, p_failure, p_stuck;
  std::optional<Number> expected_rounds;  // absent when infinite (P(stuck) > 0)
  int states = 0;
  double residual = 0.0;
  std::string solver;  // the solver that ran at this point (the report's is the last point's)
};

// The guaranteed range of P(success) between two neighbouring points of the grid.
struct SweepCell {
  long long robots = 0;
  mpq_class from, to;
  double low = 0.0, high = 1.0;  // P(success) lies in [low, high] at every value in [from, to]
  bool reached = false;          // the gap of the refinement was reached (else the bounds are wider)
};

struct SweepReport {
  std::string source;  // the model as given
  std::string model_name;
  SweepGrid grid;
  std::string solver;
  std::vector<SweepPoint> points;  // robots outermost, then the grid in order
  std::vector<SweepCell> cells;    // with cell_bounds: robots outermost, then the cells in order
};

// Every point is the facade's analyze of a copy of the model with the parameter set there (the model
// is validated again at each point, so a value that breaks a distribution is an InputError naming it).
SweepReport sweep(const LoadedModel& model, const SweepRequest& request);

std::string sweep_csv(const SweepReport& report);   // robots,NAME,p_success,p_failure,p_stuck,expected_rounds
std::string sweep_json(const SweepReport& report);  // `mrsc sweep --json`
// P(success) against the parameter, one line per number of robots (with the cells' bounds as a band
// around it), as a standalone SVG document.
std::string sweep_svg(const SweepReport& report);

}  // namespace mrsc
