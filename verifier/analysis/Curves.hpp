// The multi-foraging domain's results read off over time (Figs. 5.12-5.14), exactly: the mean and
// standard deviation of each role's share, and P(task state u reached by round t), per round.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <string>
#include <vector>

namespace mrsc {

struct Curves {
  long rounds = 0;                                    // t = 0..rounds
  std::vector<std::string> roles;                     // by role
  std::vector<std::vector<double>> share_mean;        // [role][t]: E[share of the role after t rounds]
  std::vector<std::vector<double>> share_sd;          // [role][t]: its standard deviation over trials
  std::vector<std::vector<double>> reached;           // [task state][t]: P(reached by round t)
  std::vector<double> success, failure;               // [t]: P(success / failure within t rounds)
  int task_chain_states = 0;        // the chain of the task (s, counts), absorbing
  int allocation_chain_states = 0;  // the chain of the allocation alone (FreeRunning)
  std::int64_t transitions = 0;
  double seconds = 0.0;
};

// Two chains of the model (model.robots robots): the task's, for `reached`, and the allocation
// process's, whose rounds the task's verdict does not stop, for the shares (docs/semantics.md,
// "Curves over time"). Both iterated forward in doubles for `rounds` rounds.
Curves exact_curves(const Model& model, long rounds, const BuildOptions& options);

}  // namespace mrsc
