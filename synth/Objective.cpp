// The objective of the PAct-NoIS-NoComm methods and its feasibility rule (docs/synthesis.md,
// "Objectives").
#include "mrsc/synth/Objective.hpp"

#include <algorithm>
#include <cstdio>

namespace mrsc::synth {

namespace {
std::string g(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

std::string Objective::describe() const {
  std::string s = kind == Kind::Success ? "P(success)" : "P(success within " + std::to_string(horizon) + " rounds)";
  if (max_expected_rounds) s += " subject to E[rounds] <= " + g(*max_expected_rounds);
  return s;
}

void Objective::configure(EvaluatorOptions& options) const {
  if (kind == Kind::Within) options.horizon = horizon;
}

double Objective::value(const Evaluation& e) const {
  if (kind == Kind::Within) return e.p_within.value_or(0.0);
  return e.p_success;
}

double Objective::violation(const Evaluation& e) const {
  if (!max_expected_rounds) return 0.0;
  if (!e.expected_rounds) return kInfeasible;
  const double t = *max_expected_rounds;
  return *e.expected_rounds <= t ? 0.0 : std::min(kInfeasible, (*e.expected_rounds - t) / t);
}

double Objective::fitness(const Evaluation& e) const {
  const double v = violation(e);
  return v > 0 ? -v : value(e);
}

}  // namespace mrsc::synth
