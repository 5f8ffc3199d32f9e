// A deliberately naive exact evaluator of docs/semantics.md, for the tests only: it enumerates every
// robot's draws and every order of the acting robots over the full tuple (m_1..m_N), in rationals.
#pragma once

#include "mrsc/model/Model.hpp"

#include <gmpxx.h>

#include <compare>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace mrsc::test {

struct BruteForceOptions {
  int horizon = 0;                      // K: success_within / failure_within are given for k = 0..K
  std::size_t max_states = 20000;       // reachable system states (s, m_1..m_N): LimitError beyond
  std::size_t max_branches = 4000000;   // branches enumerated for one round: LimitError beyond
  std::size_t max_unknowns = 3000;      // size of one dense linear system: LimitError beyond
  bool edge_flows = false;              // also give edge_flow (one more solve per task edge)
};

// semantics.md, "State": the task state and every robot's internal state, robot by robot, and
// where the world has roles (a population world) every robot's role.
struct SystemState {
  StateId task = -1;
  std::vector<IStateId> robots;  // m_1..m_N
  std::vector<int> roles;        // ρ_1..ρ_N; empty in a task-graph world
  friend auto operator<=>(const SystemState&, const SystemState&) = default;
};

// How one round ends (semantics.md, steps 5 and 6), with the task states it passed through.
struct RoundEnd {
  enum class Kind { Continue, Success, Failure };
  Kind kind = Kind::Continue;
  // Continue: the state the next round starts from. Success: task = the terminal state reached,
  // robots empty. Failure: task = -1, robots empty (what failed does not matter afterwards).
  SystemState next;
  // Indexed by StateId: 1 if s_cur took that value during the round, the round's s included.
  std::vector<char> reached;
  // Cr: bit c set when message c was sent in this round by some robot (for sent(c) properties).
  std::uint64_t sent = 0;
  friend auto operator<=>(const RoundEnd&, const RoundEnd&) = default;
};

// The exact distribution of how one round from `from` (a non-terminal task state) ends; equal
// records are merged (their probabilities added). Throws InputError on a model it cannot evaluate
// exactly, LimitError when the enumeration exceeds options.max_branches.
std::map<RoundEnd, mpq_class> round_distribution(const Model& model, const SystemState& from,
                                                 const BruteForceOptions& options = {});

struct BruteForceResult {
  mpq_class success, failure, stuck;          // stuck: the trial never ends; computed on its own
  std::vector<mpq_class> terminal;            // by StateId: P(success in that terminal state)
  std::vector<mpq_class> reach;               // by StateId: P(s_cur takes that value at some moment)
  // With options.edge_flows, by index into model.task.edges: P(s_cur steps from the edge's source to
  // its target at some moment). Empty otherwise.
  std::vector<mpq_class> edge_flow;
  std::vector<mpq_class> success_within;      // [k] = P(success in round k or earlier), k = 0..K
  std::vector<mpq_class> failure_within;      // [k] = P(failure in round k or earlier), k = 0..K
  std::optional<mpq_class> expected_rounds;   // E[rounds]; only when stuck == 0
  std::optional<mpq_class> expected_rounds_given_success;  // E[rounds | success]; when success > 0
  std::size_t system_states = 0;              // reachable system states at the start of a round
};

// Builds the chain over every reachable (s, m_1..m_N) and solves it exactly. Throws InputError on a
// model without a controller or with inexact distributions, LimitError past the options' guards.
BruteForceResult brute_force(const Model& model, const BruteForceOptions& options = {});

}  // namespace mrsc::test
