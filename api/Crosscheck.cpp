// The facade's crosscheck (api/Crosscheck.hpp), moved out of cli/CrosscheckCommand.cpp: the options
// as the engine takes them, the run, and the --json object.
#include "mrsc/api/Crosscheck.hpp"

#include "mrsc/api/Json.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <cmath>

namespace mrsc {

int CrosscheckReport::exit_code() const {
  if (result.simulation.interrupted) return result.simulation.interrupted_by_signal ? 130 : 3;
  return result.agree() ? 0 : 1;
}

CrosscheckReport crosscheck(LoadedModel model, const CrosscheckRequest& request) {
  CrosscheckOptions o;
  o.simulation = request.simulation;
  o.analysis.solver.kind = solver::parse_solver_kind(request.solver);
  o.analysis.build.max_states = request.max_states;
  o.analysis.build.lump = !request.no_lumping;
  o.analysis.build.stop = request.stop;
  o.analysis.solver.stop = request.stop;
  o.simulation.stop_condition = request.stop;
  if (request.robots) set_robots(model, *request.robots);
  require_controller(model.model);
  CrosscheckReport rep;
  rep.result = crosscheck(model.model, o);
  rep.model = std::move(model);
  return rep;
}

nlohmann::ordered_json crosscheck_json(const CrosscheckReport& rep) {
  const CrosscheckResult& r = rep.result;
  const bool interrupted = r.simulation.interrupted;
  nlohmann::ordered_json j;
  j["model"] = rep.model.source;
  j["robots"] = rep.model.model.robots;
  j["max_rounds"] = r.simulation.max_rounds;
  j["trials"] = r.simulation.trials;
  j["seed"] = r.simulation.seed;
  j["confidence"] = r.simulation.confidence;
  j["solver"] = r.exact.solver;
  nlohmann::ordered_json cmp = nlohmann::ordered_json::array();
  for (const auto& c : r.comparisons)
    cmp.push_back({{"quantity", c.quantity},
                   {"exact", c.exact},
                   {"estimate", c.estimate.estimate},
                   {"low", c.estimate.low},
                   {"high", c.estimate.high},
                   {"method", std::string(mc::method_name(c.estimate.method))},
                   {"z", std::isfinite(c.z) ? nlohmann::ordered_json(c.z) : nlohmann::ordered_json(c.z > 0 ? "inf" : "-inf")},
                   {"agree", c.agree}});
  j["comparisons"] = cmp;
  j["p_success"] = r.exact.p_success.value;
  j["p_stuck"] = r.exact.p_stuck.value;
  j["timeouts"] = r.simulation.timeouts;
  j["agree"] = r.agree();
  j["interrupted"] = interrupted;
  j["stopped_by"] = interrupted ? nlohmann::ordered_json(r.simulation.stopped_by) : nlohmann::ordered_json(nullptr);
  j["underflow"] = r.underflow();
  j["underflow_source"] = r.tiny_probability ? nlohmann::ordered_json(r.tiny_probability->str()) : nlohmann::ordered_json(nullptr);
  return j;
}

std::string to_json(const CrosscheckReport& report) { return json_text(crosscheck_json(report)); }

}  // namespace mrsc
