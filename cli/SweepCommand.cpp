// `mrsc sweep MODEL --param NAME=FROM:TO:STEPS [--robots LIST]`: the exact P(success) over a grid of one
// parameter (the facade's sweep, api/Sweep.hpp) as a table, CSV, JSON and an SVG picture.
#include "Commands.hpp"
#include "Distributed.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/api/Sweep.hpp"
#include "mrsc/api/SweepShare.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include <cstdio>
#include <iostream>

namespace mrsc::cli {
namespace {

struct SweepArgs {
  std::string model;
  std::vector<std::string> params;  // one NAME=FROM:TO:STEPS, any number of NAME=VALUE
  std::string robots;               // "2", "1,2,5", "2:6"
  std::string solver = "topological";
  long long max_states = 10'000'000;
  std::optional<long long> threads;  // default: every hardware thread, one per rank under mpirun -np K > 1
  std::string csv, svg;
  bool json = false;
  bool bounds = false;
  std::optional<std::string> bound_gap;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

// --robots LIST: numbers and ranges A:B, separated by commas ("1,2,5", "2:6", "1,4:6").
std::vector<long long> parse_robots_list(const std::string& text) {
  std::vector<long long> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto colon = item.find(':');
    const std::string expected = "a list of numbers of robots from 1 to " + std::to_string(kMaxRobots) + " and ranges A:B, e.g. 1,2,5 or 2:6";
    if (colon == std::string::npos) {
      out.push_back(static_cast<long long>(parse_integer("--robots", item, 1, kMaxRobots, expected)));
    } else {
      const auto a = static_cast<long long>(parse_integer("--robots", item.substr(0, colon), 1, kMaxRobots, expected));
      const auto b = static_cast<long long>(parse_integer("--robots", item.substr(colon + 1), 1, kMaxRobots, expected));
      if (b < a) throw InputError("--robots " + text + ": the range " + item + " is empty (A:B needs A <= B)");
      if (b - a > 1000) throw InputError("--robots " + text + ": the range " + item + " has more than 1001 values");
      for (long long n = a; n <= b; ++n) out.push_back(n);
    }
    if (out.size() > 1001) throw InputError("--robots " + text + ": more than 1001 numbers of robots");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// A grid value for the table: 8 significant digits of the exact value (1e-400 is 0 as a double), and
// the exact text in the heading when it is short.
std::string sweep_value_text(const mpq_class& v) {
  const mpf_class f(v, 128);
  char buf[64];
  gmp_snprintf(buf, sizeof buf, "%.8Fg", f.get_mpf_t());
  return buf;
}
std::string sweep_heading_value(const mpq_class& v) {
  const std::string exact = exact_text(v);
  return exact.size() <= 40 ? exact : sweep_value_text(v);
}

bool is_grid(const std::string& text) {
  const auto eq = text.find('=');
  return eq != std::string::npos && text.find(':', eq) != std::string::npos;
}

// The sweep, shared between the ranks of an MPI job: each does its share of the jobs (SweepShare: job j
// on rank j mod K), and rank 0 puts the parts together, exactly, in grid order. Other ranks get an
// empty report. A failure stops the rank that meets it; the others learn it at the exchange (agree),
// and of several, the one at the lowest job is reported: the one a single process would meet first.
SweepReport run_shared(const LoadedModel& m, SweepRequest request) {
  if (dist::size() == 1) return sweep(m, request);
  // A failure before the sweep (a model missing on one node, rank 0's output files) is learnt now,
  // not after every other rank has done its share.
  if (auto failed = dist::agree({})) throw dist::RankFailure(*failed);
  request.share = {dist::rank(), dist::size()};
  request.on_job = [](std::size_t job) { dist::set_failure_position(job + 1); };
  SweepReport part = sweep(m, request);
  dist::set_failure_position(0);
  if (auto failed = dist::agree({})) throw dist::RankFailure(*failed);
  const std::vector<std::string> parts = dist::gather(encode_sweep_part(part));
  if (!dist::root()) return {};
  return merge_sweep_parts(part, request, parts);
}

int run_sweep(const SweepArgs& opt) {
  SweepRequest request;
  int grids = 0;
  std::vector<ParameterSetting> held;
  require_parameters_once(opt.params);  // the grid and the held values: each name once
  for (const auto& p : opt.params) {
    if (is_grid(p)) {
      request.grid = parse_sweep_grid(p);
      ++grids;
      continue;
    }
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--param " + p + ": expected NAME=FROM:TO:STEPS (the grid) or NAME=VALUE (held fixed)");
    held.push_back(parse_parameter_setting(p));
  }
  if (grids != 1)
    throw InputError(std::string("sweep needs exactly one --param NAME=FROM:TO:STEPS, the parameter to sweep; got ") + std::to_string(grids));
  request.robots = parse_robots_list(opt.robots);
  request.solver = opt.solver;
  request.max_states = static_cast<std::uint64_t>(opt.max_states);
  // K ranks already share the machine's cores (one each, as mpirun places them): a rank's chain is
  // built on one thread unless --threads says otherwise.
  request.threads = opt.threads ? static_cast<int>(*opt.threads) : dist::size() > 1 ? 1 : 0;
  request.cell_bounds = opt.bounds;
  if (opt.bound_gap) {
    if (!opt.bounds) throw InputError("--bound-gap is for --bounds");
    request.bound_gap = parse_real("--bound-gap", *opt.bound_gap, "a gap between 1e-12 and 1");
    if (!(request.bound_gap >= 1e-12 && request.bound_gap <= 1))
      throw InputError("--bound-gap must be between 1e-12 and 1, got " + *opt.bound_gap);
  }
  std::optional<OutputFile> csv, svg;
  if (!opt.csv.empty() && opt.csv == opt.svg) throw InputError("--csv and --svg name the same file, " + opt.csv);
  RunContext ctx(*opt.run, "sweep", opt.json);
  request.stop = ctx.stop();
  LoadedModel m = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes());
  set_parameter_values(m, held);  // validated once after all: two observations of a state can move together
  // Opened before the run (a directory that does not exist stops it at once), committed after it.
  // Under mpirun rank 0 alone writes them.
  if (dist::root() && !opt.csv.empty() && opt.csv != "-") csv.emplace(opt.csv);
  if (dist::root() && !opt.svg.empty()) svg.emplace(opt.svg);
  const SweepReport rep = run_shared(m, request);
  if (!dist::root()) return 0;
  ctx.computed();
  nlohmann::json files = nlohmann::json::array();
  if (csv) {
    csv->write(sweep_csv(rep));
    files.push_back(written_file<nlohmann::json>(csv->path(), "csv", csv->commit()));
  }
  if (svg) {
    svg->write(sweep_svg(rep));
    files.push_back(written_file<nlohmann::json>(svg->path(), "svg", svg->commit()));
  }
  if (opt.json) {
    nlohmann::json j = nlohmann::json::parse(sweep_json(rep));
    j["files"] = files;
    std::cout << json_text(j) << "\n";
    return 0;
  }
  if (opt.csv == "-") {
    std::cout << sweep_csv(rep);
    return 0;
  }
  std::printf("%s%s\n", rep.source.c_str(), rep.model_name.empty() ? "" : (" \"" + rep.model_name + "\"").c_str());
  std::printf("  sweep of %s from %s to %s in %d steps, solver %s\n\n", rep.grid.parameter.c_str(), sweep_heading_value(rep.grid.from).c_str(),
              sweep_heading_value(rep.grid.to).c_str(), rep.grid.steps, rep.solver.c_str());
  std::printf("  %6s  %-14s %-14s %-14s %-14s %s\n", "robots", "value", "P(success)", "P(failure)", "P(stuck)", "E[rounds]");
  for (const auto& p : rep.points)
    std::printf("  %6lld  %-14s %-14.10g %-14.10g %-14.10g %s\n", p.robots, sweep_value_text(p.value).c_str(), p.p_success.value, p.p_failure.value,
                p.p_stuck.value, p.expected_rounds ? fixed(p.expected_rounds->value, 4).c_str() : "infinite");
  if (!rep.cells.empty()) {
    std::printf("\n  guaranteed P(success) over each cell (interval chain, IMC relaxation, branch and bound to gap %g)\n", request.bound_gap);
    std::printf("  %6s  %-29s %s\n", "robots", "cell", "P(success) in");
    for (const auto& c : rep.cells)
      std::printf("  %6lld  [%-12s, %-12s]  [%.10g, %.10g]%s\n", c.robots, sweep_value_text(c.from).c_str(), sweep_value_text(c.to).c_str(), c.low, c.high,
                  c.reached ? "" : "  (gap not reached)");
  }
  for (const auto& f : files) std::printf("\nwrote %s", f["path"].get<std::string>().c_str());
  if (!files.empty()) std::printf("\n");
  return 0;
}

}  // namespace

void register_sweep(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Exact P(success) over a grid of one parameter, for one or more numbers of robots. Under `mpirun -np K` the K processes share the "
                                     "points and print, from rank 0, exactly what one process prints (docs/scaling.md)");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  cmd->add_option("--param", opt->params,
                  "NAME=FROM:TO:STEPS: the parameter to sweep, STEPS equal steps (STEPS+1 points, both ends included; STEPS as 1000 or 1e3, "
                  "FROM and TO exact as in a model file, 0.1, 1/3, 1e-400); NAME=VALUE: a parameter held at VALUE. NAME is a declared "
                  "parameter or a probability by name (O(S, x), act[K], ...); repeatable, each NAME once")
      ->required()
      ->type_name("NAME=...");
  cmd->add_option("--robots", opt->robots, "Numbers of robots: a list and ranges, e.g. 2 or 1,2,5 or 2:6 (default: the file's)")->type_name("LIST");
  cmd->add_option("--solver", opt->solver, "Linear solver: " + solver::solver_kind_names())->capture_default_str();
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building a chain beyond this many states (exit 3)");
  add_integer(cmd, "--threads", opt->threads, 0, 256,
              "Threads building and solving each chain (0: every hardware thread, the default; under mpirun -np K > 1 the default is 1 "
              "per rank); the results are the same for any number");
  cmd->add_option("--csv", opt->csv, "Write the table as CSV (robots,NAME,p_success,p_failure,p_stuck,expected_rounds); - for stdout")
      ->type_name("FILE");
  cmd->add_option("--svg", opt->svg, "Write P(success) against the parameter as an SVG picture, one line per number of robots")->type_name("FILE");
  cmd->add_flag("--bounds", opt->bounds,
                "Also bound P(success) soundly over each cell between two grid points (as analyze --param NAME=LOW:HIGH; a declared parameter)");
  cmd->add_option("--bound-gap", opt->bound_gap, "With --bounds: refine each cell until the gap is at most this (default 1e-3)")->type_name("G");
  cmd->add_flag("--json", opt->json, "Print one JSON object: the grid, every point, and the files written");
  add_run_options(cmd, opt->run, true);
  cmd->callback([&run, opt] { run = [opt] { return run_sweep(*opt); }; });
}

}  // namespace mrsc::cli
