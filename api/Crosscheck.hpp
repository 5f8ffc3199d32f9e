// The facade's crosscheck (mrsc/mrsc.hpp): `mrsc crosscheck MODEL` as a function, the exact analysis and
// a Monte Carlo run of the same model compared quantity by quantity, with the command's --json.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/verifier/analysis/Crosscheck.hpp"

#include <optional>
#include <string>

namespace mrsc {

struct CrosscheckRequest {
  std::optional<long long> robots;
  std::string solver = "topological";  // the exact side's
  std::uint64_t max_states = 10'000'000;
  bool no_lumping = false;
  mc::SimulationOptions simulation;    // the Monte Carlo side's (its stop_condition is set from `stop`)
  const StopCondition* stop = nullptr;
};

struct CrosscheckReport {
  LoadedModel model;  // with the robots applied
  CrosscheckResult result;
  // 130 or 3 when the Monte Carlo run was interrupted (signal, time limit), 1 when an interval misses
  // the exact value, else 0 (the command's exit code).
  int exit_code() const;
};

CrosscheckReport crosscheck(LoadedModel model, const CrosscheckRequest& request = {});
std::string to_json(const CrosscheckReport& report);  // `mrsc crosscheck --json`, as printed

}  // namespace mrsc
