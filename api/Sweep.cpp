// The grid of `mrsc sweep` (api/Sweep.hpp): parsing NAME=FROM:TO:STEPS, one exact analysis per point,
// and the CSV and JSON tables. The picture is SweepPicture.cpp.
#include "mrsc/api/Sweep.hpp"

#include "mrsc/api/Json.hpp"
#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Probability.hpp"
#include "mrsc/model/StopCondition.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <stdexcept>

namespace mrsc {
namespace {

std::string g17(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A number of the grid's ends: what a model file accepts as a probability literal, or any decimal
// (a parameter need not be a probability; set_parameter checks its range).
mpq_class grid_number(const std::string& text, const std::string& whole, const char* which) {
  std::string why;
  std::string body = text;
  bool negative = false;
  if (!body.empty() && body[0] == '-') {
    negative = true;
    body.erase(0, 1);
  }
  auto p = Probability::parse(body, &why);
  if (body.empty() || !p)
    throw InputError("--param " + whole + ": " + which + " '" + text + "' is not a number (a decimal such as 0.1 or a fraction such as 1/3)");
  return negative ? mpq_class(-p->exact()) : p->exact();
}

}  // namespace

mpq_class SweepGrid::at(int i) const {
  if (i == steps) return to;  // exactly the end, whatever the arithmetic
  mpq_class r = from + (to - from) * mpq_class(i, steps);
  r.canonicalize();
  return r;
}

SweepGrid parse_sweep_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--param " + text + ": expected NAME=FROM:TO:STEPS (e.g. misread=0.05:0.2:15)");
  SweepGrid grid;
  grid.parameter = text.substr(0, eq);
  const std::string rest = text.substr(eq + 1);
  const auto c1 = rest.find(':');
  const auto c2 = c1 == std::string::npos ? std::string::npos : rest.find(':', c1 + 1);
  if (c1 == std::string::npos || c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos)
    throw InputError("--param " + text + ": expected NAME=FROM:TO:STEPS, three fields after '=' separated by ':'");
  grid.from = grid_number(rest.substr(0, c1), text, "FROM");
  grid.to = grid_number(rest.substr(c1 + 1, c2 - c1 - 1), text, "TO");
  const std::string steps = rest.substr(c2 + 1);
  const auto n = parse_whole_number(steps);  // the rule of every integer option: 1000 or 1e3
  if (!n || *n < 1 || *n > static_cast<std::uint64_t>(kMaxSweepSteps))
    throw InputError("--param " + text + ": STEPS must be a whole number from 1 to " + std::to_string(kMaxSweepSteps) + " (as 1000 or 1e3), got '" + steps + "'");
  grid.steps = static_cast<int>(*n);
  if (grid.from > grid.to) throw InputError("--param " + text + ": FROM must not be above TO");
  return grid;
}

SweepReport sweep(const LoadedModel& model, const SweepRequest& request) {
  SweepReport rep;
  rep.source = model.source;
  rep.model_name = model.model.name;
  rep.grid = request.grid;
  std::vector<std::optional<long long>> robots;
  for (long long n : request.robots) robots.emplace_back(n);
  if (robots.empty()) robots.emplace_back(std::nullopt);
  const std::size_t jobs = robots.size() * static_cast<std::size_t>(request.grid.steps + 1);
  const SweepShare& share = request.share;
  if (share.count < 1 || share.index < 0 || share.index >= share.count)
    throw std::invalid_argument("sweep: share " + std::to_string(share.index) + " of " + std::to_string(share.count));
  const auto count = static_cast<std::size_t>(share.count), index = static_cast<std::size_t>(share.index);
  const std::size_t total = jobs / count + (index < jobs % count ? 1 : 0);  // this share's jobs
  std::size_t job = 0;
  for (const auto& n : robots)
    for (int i = 0; i <= request.grid.steps; ++i, ++job) {
      if (!share.mine(job)) continue;
      if (request.on_job) request.on_job(job);
      poll(request.stop, "sweep");
      LoadedModel at = model;
      const mpq_class v = request.grid.at(i);
      set_parameter(at, request.grid.parameter, v);  // exactly: the text of 1e-400 would be 401 digits
      AnalyzeRequest a;
      a.robots = n;
      a.solver = request.solver;
      a.max_states = request.max_states;
      a.threads = request.threads;
      a.stop = request.stop;
      const AnalyzeReport r = analyze(std::move(at), a);
      SweepPoint p;
      p.robots = r.result.robots;
      p.value = v;
      p.p_success = r.result.p_success;
      p.p_failure = r.result.p_failure;
      p.p_stuck = r.result.p_stuck;
      p.expected_rounds = r.result.expected_rounds;
      p.states = r.result.states;
      p.residual = r.result.residual;
      p.solver = r.result.solver;
      rep.solver = r.result.solver;
      rep.points.push_back(std::move(p));
      if (request.cell_bounds && i < request.grid.steps) {
        // The cell to the right of this point, bounded over its whole width.
        LoadedModel cell_model = model;
        AnalyzeRequest b = a;
        b.param_intervals = {ParameterInterval{request.grid.parameter, v, request.grid.at(i + 1)}};
        b.bound_gap = request.bound_gap;
        b.refine_rounds = false;  // a cell reports P(success) only
        const AnalyzeReport cr = analyze(std::move(cell_model), b);
        SweepCell c;
        c.robots = cr.result.robots;
        c.from = v;
        c.to = request.grid.at(i + 1);
        c.low = cr.bounds->success.low;
        c.high = cr.bounds->success.high;
        c.reached = cr.bounds->reached;
        rep.cells.push_back(c);
      }
      if (request.stop) {
        Progress pr;
        pr.stage = "sweep";
        pr.unit = share.count == 1 ? "points" : "points (this process's share)";
        pr.done = rep.points.size();
        pr.total = total;
        request.stop->report(pr);
      }
    }
  return rep;
}

std::string sweep_csv(const SweepReport& rep) {
  std::string out = "robots," + rep.grid.parameter + ",p_success,p_failure,p_stuck,expected_rounds\n";
  // A parameter name may hold a comma or a quote (a rule's text): quote it as RFC 4180 says.
  if (rep.grid.parameter.find_first_of(",\"") != std::string::npos) {
    std::string q = "\"";
    for (char c : rep.grid.parameter) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    out = "robots," + q + "\",p_success,p_failure,p_stuck,expected_rounds\n";
  }
  for (const auto& p : rep.points)
    out += std::to_string(p.robots) + "," + g17(p.value.get_d()) + "," + g17(p.p_success.value) + "," + g17(p.p_failure.value) + "," +
           g17(p.p_stuck.value) + "," + (p.expected_rounds ? g17(p.expected_rounds->value) : std::string("inf")) + "\n";
  return out;
}

std::string sweep_json(const SweepReport& rep) {
  auto number = [](const Number& n) {
    nlohmann::json j = n.value;
    return j;
  };
  nlohmann::ordered_json j;
  j["model"] = rep.source;
  j["name"] = rep.model_name;
  j["parameter"] = rep.grid.parameter;
  j["from"] = exact_text(rep.grid.from);
  j["to"] = exact_text(rep.grid.to);
  j["steps"] = rep.grid.steps;
  j["solver"] = rep.solver;
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (const auto& p : rep.points) {
    nlohmann::ordered_json e;
    e["robots"] = p.robots;
    e["value"] = p.value.get_d();
    e["value_exact"] = exact_text(p.value);
    e["p_success"] = number(p.p_success);
    if (p.p_success.exact) e["p_success_exact"] = p.p_success.exact->get_str();
    e["p_failure"] = number(p.p_failure);
    e["p_stuck"] = number(p.p_stuck);
    if (p.expected_rounds) e["expected_rounds"] = p.expected_rounds->value;
    else e["expected_rounds"] = nullptr;
    e["states"] = p.states;
    e["residual"] = p.residual;
    pts.push_back(std::move(e));
  }
  j["points"] = std::move(pts);
  if (!rep.cells.empty()) {
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (const auto& c : rep.cells)
      cells.push_back({{"robots", c.robots}, {"from", c.from.get_d()}, {"to", c.to.get_d()}, {"p_success_low", c.low},
                       {"p_success_high", c.high}, {"gap_reached", c.reached}});
    j["cells"] = std::move(cells);
  }
  return json_text(j);
}

}  // namespace mrsc
