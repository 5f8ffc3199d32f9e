// `mrsc synth`: the four synthesis methods of Section 4.2 (Figs. 4.4-4.7) and the gradient optimizer,
// behind one options struct; each returns the model with its controller and the decisions it made.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/synth/Decision.hpp"
#include "mrsc/synth/Evaluator.hpp"
#include "mrsc/synth/Objective.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc::synth {

enum class Method {
  DActNoISNoComm,  // Fig. 4.4, Section 4.2.2
  DActISNoComm,    // Fig. 4.5, Section 4.2.3
  DActNoISComm,    // Fig. 4.6, Section 4.2.4
  PActNoISNoComm,  // Fig. 4.7, Section 4.2.5 (genetic algorithm, or the gradient optimizer)
};
std::string_view method_name(Method m);  // "dact-nois-nocomm", ...
std::optional<Method> parse_method(std::string_view name);

// Method 1 (and the baseline every other method starts from).
struct BaselineOptions {
  std::optional<double> alpha;  // keep only (x, a) pairs whose probability of being correct is > alpha
};

// Method 2.
struct InternalStateOptions {
  int max_candidates = 8;          // observations scored per decision (the most frequent first)
  int max_istates = 64;            // internal state values at most
  std::size_t max_paths = 1000;    // task paths at most (LimitError beyond)
  int max_passes = 4;              // passes over all paths until nothing changes
  bool refine = false;             // beyond Fig. 4.5: re-choose each transition's observation by P(success)
                                   // of the finished controller (one pass of coordinate ascent)
  bool always_resolve = false;     // Figs. 4.5 and 4.6 literally: resolve every troublesome aliasing (method 2)
                                   // and give every state that needs one a message (method 3), even when
                                   // the evaluator scores the controller without it higher
};

// Method 3.
enum class MessageSet {
  Relative,  // X_m(s): observations of s that occur in none of the states where s's actions are wrong
  Unique,    // X_m(s) of Fig. 4.6 as written: X_c(s), the observations that occur only in s
};
enum class ColoringKind { Greedy, Exact };
struct CommunicationOptions {
  MessageSet message_set = MessageSet::Relative;
  ColoringKind coloring = ColoringKind::Greedy;
  double coloring_time_limit = 10.0;  // seconds, exact colouring only
  int max_candidates = 8;
};

// Method 4 with the genetic algorithm (Fig. 4.7).
struct GeneticOptions {
  int population = 20;
  int generations = 30;
  double elite = 20.0;      // percent of the population kept (at least one chromosome)
  double mutation = 40.0;   // percent of the population made by one-gene mutation of an elite
  double crossover = 40.0;  // percent made by one-point crossover of two elites
  bool seed_baseline = true;  // the first initial chromosome is the deterministic baseline (all 1)
};

// Method 4 with the exact gradient and NLopt.
enum class GradientAlgorithm { Lbfgs, Mma };
struct GradientOptimizerOptions {
  GradientAlgorithm algorithm = GradientAlgorithm::Lbfgs;  // MMA is used whenever there is a constraint
  int starts = 5;              // the baseline (all 1) and starts - 1 random points
  int max_evaluations = 500;   // value-and-gradient solves per start
  // Lower bound of every probability (the upper bound is 1); unset: 10^-digits, the smallest written
  // step, so that no rule is switched off by default. 0 lets a rule reach p = 0 (it is kept with p = 0).
  std::optional<double> lower;
};

enum class Optimizer { Genetic, Gradient };

struct SynthOptions {
  Method method = Method::DActNoISNoComm;
  EvaluatorOptions evaluator;
  // Methods 2 and 3: O(s, x) <= noise_floor counts as "x does not occur in s" in the structural steps.
  // Unset (the default, `--noise-floor auto`): the method runs once with each floor of
  // noise_floor_candidates() and the result with the highest P(success) by the evaluator is kept
  // (ties to the lower floor); SynthesisResult::noise_floor says which and what the others scored.
  std::optional<double> noise_floor;
  BaselineOptions baseline;
  InternalStateOptions internal_state;
  CommunicationOptions communication;
  Optimizer optimizer = Optimizer::Genetic;
  GeneticOptions genetic;
  GradientOptimizerOptions gradient;
  Objective objective;       // method 4 only
  std::uint64_t seed = 1;    // the GA's and the multi-start's random numbers
  int digits = 4;            // method 4: decimals of the written probabilities (Table 5.4 has 4)
  // When given, the best controller evaluated so far is kept here (by the objective's fitness), for
  // a run stopped by evaluator.stop before it ends.
  BestSoFar* best_so_far = nullptr;
};

// How the noise floor of methods 2 and 3 was set: given, or chosen among the candidates.
struct NoiseFloorChoice {
  struct Tried {
    double floor = 0.0;
    double p_success = 0.0;  // of that floor's result, by the evaluator
    long evaluations = 0;    // that floor's synthesis (its final evaluation included)
    double seconds = 0.0;
    bool chosen = false;
    std::string skipped;     // not empty: that floor's run hit a guard (--max-states, memory) and has no result
  };
  bool automatic = false;     // --noise-floor auto
  double chosen = 0.0;        // the floor the result was made with
  std::vector<Tried> tried;   // automatic: every candidate, in increasing order of floor
};

struct SynthesisResult {
  Model model;                       // the input's world and task with the synthesized controller
  Method method = Method::DActNoISNoComm;
  std::vector<Decision> decisions;   // in the order they were made
  std::optional<Evaluation> evaluation;  // the final controller by the evaluator (when a method used it)
  std::string evaluator;             // Evaluator::describe()
  std::optional<NoiseFloorChoice> noise_floor;  // methods 2 and 3
  long evaluations = 0;              // evaluator calls (method 4 gradient: value-and-gradient solves)
  double evaluation_seconds = 0.0;   // time spent in them
  double seconds = 0.0;              // the whole synthesis
};

// Checks the options (InputError naming the command-line option) and runs the method on the model's
// world and task with model.robots robots; any controller the model has is ignored.
SynthesisResult synthesize(const Model& model, const SynthOptions& options);

// The floors `--noise-floor auto` tries: 0 and every distinct value of O(s, x) in (0, 1) over all
// states, ascending. The floor enters the methods only through O(s, x) > floor, so every
// floor in [0, 1) gives the same structure, hence the same result, as the largest candidate <= it:
// the candidates are all the different results a floor can give.
std::vector<double> noise_floor_candidates(const Model& model);

// Throws InputError when an option is out of range or does not apply to the method.
void validate(const SynthOptions& options);

}  // namespace mrsc::synth
