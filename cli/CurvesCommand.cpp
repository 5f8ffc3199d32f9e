// `mrsc curves MODEL`: the allocation over time and the task's progress, per round, by the exact
// chain, Monte Carlo and the mean-field limit (docs/foraging.md; Figs. 5.12-5.14 of the dissertation).
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/montecarlo/Interval.hpp"
#include "mrsc/montecarlo/SimulateCurves.hpp"
#include "mrsc/verifier/analysis/Curves.hpp"
#include "mrsc/verifier/analysis/MeanField.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>
#include <iostream>

namespace mrsc::cli {
namespace {

struct CurvesOptions {
  std::string model;
  std::optional<long long> robots;
  std::optional<long long> rounds;
  std::vector<std::string> methods{"exact"};
  long long trials = 1000;
  long long seed = 1;
  int threads = 0;
  long long max_states = 10'000'000;
  std::string csv;
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

bool wants(const CurvesOptions& o, const char* method) {
  for (const auto& m : o.methods)
    if (m == method || m == "all") return true;
  return false;
}

int run_curves(const CurvesOptions& opt) {
  for (const auto& m : opt.methods)
    if (m != "exact" && m != "mc" && m != "meanfield" && m != "all")
      throw InputError("--method must be exact, mc, meanfield or all, got '" + m + "'");
  RunContext ctx(*opt.run, "curves", opt.json);
  LoadedModel r = load_model(opt.model, opt.json || ctx.quiet(), ctx.max_input_bytes(), ctx.parameters());
  Model& m = r.model;
  apply_robots(m, opt.robots);
  require_controller(m);
  const long T = opt.rounds ? static_cast<long>(*opt.rounds) : m.horizon.value_or(100);
  if (T < 0 || T > 10'000'000) throw InputError(SourceLoc{m.file, 0, 0}, "task.horizon must be between 0 and 10000000 rounds for curves, got " + std::to_string(T));
  if (!m.population && (wants(opt, "mc") || wants(opt, "meanfield")))
    throw InputError(SourceLoc{m.file, 0, 0}, "Monte Carlo and mean-field curves are for population worlds (world.kind: population); use --method exact");

  std::optional<Curves> exact;
  std::optional<mc::McCurves> sim;
  std::optional<MeanFieldCurves> field;
  if (wants(opt, "exact")) {
    BuildOptions b;
    b.max_states = static_cast<std::uint64_t>(opt.max_states);
    b.stop = ctx.stop();
    exact = exact_curves(m, T, b);
  }
  if (wants(opt, "mc")) {
    mc::CurveOptions c;
    c.trials = static_cast<std::uint64_t>(opt.trials);
    c.seed = static_cast<std::uint64_t>(opt.seed);
    c.threads = opt.threads;
    c.rounds = T;
    sim = mc::simulate_curves(m, c);
  }
  if (wants(opt, "meanfield")) field = mean_field(m, T);
  ctx.computed();

  std::vector<std::string> roles = exact ? exact->roles : sim ? sim->roles : field ? field->roles : std::vector<std::string>{};
  const auto rounds = static_cast<std::size_t>(T);

  if (!opt.csv.empty()) {
    // Long format: one row per (method, round, quantity, name); low/high are the Monte Carlo interval.
    std::ostringstream f;
    f << "method,round,quantity,name,mean,sd,low,high\n";
    f.precision(12);
    for (std::size_t t = 0; t <= rounds; ++t) {
      if (exact) {
        for (std::size_t k = 0; k < roles.size(); ++k)
          f << "exact," << t << ",share," << roles[k] << "," << exact->share_mean[k][t] << "," << exact->share_sd[k][t] << ",,\n";
        for (StateId s = 0; s < m.state_count(); ++s)
          f << "exact," << t << ",reached," << m.state_name(s) << "," << exact->reached[static_cast<std::size_t>(s)][t] << ",,,\n";
        f << "exact," << t << ",success,," << exact->success[t] << ",,,\n";
        f << "exact," << t << ",failure,," << exact->failure[t] << ",,,\n";
      }
      if (sim) {
        for (std::size_t k = 0; k < roles.size(); ++k)
          f << "mc," << t << ",share," << roles[k] << "," << sim->share_mean[k][t] << "," << sim->share_sd[k][t] << ","
            << sim->share_mean[k][t] - sim->share_half_width[k][t] << "," << sim->share_mean[k][t] + sim->share_half_width[k][t] << "\n";
        for (StateId s = 0; s < m.state_count(); ++s) {
          const auto iv = mc::wilson(sim->reached[static_cast<std::size_t>(s)][t], sim->trials, sim->confidence);
          f << "mc," << t << ",reached," << m.state_name(s) << "," << iv.estimate << ",," << iv.low << "," << iv.high << "\n";
        }
        const auto su = mc::wilson(sim->success[t], sim->trials, sim->confidence), fa = mc::wilson(sim->failure[t], sim->trials, sim->confidence);
        f << "mc," << t << ",success,," << su.estimate << ",," << su.low << "," << su.high << "\n";
        f << "mc," << t << ",failure,," << fa.estimate << ",," << fa.low << "," << fa.high << "\n";
      }
      if (field)
        for (std::size_t k = 0; k < roles.size(); ++k) f << "meanfield," << t << ",share," << roles[k] << "," << field->share[k][t] << ",,,\n";
    }
    OutputFile out(opt.csv);  // whole or not at all
    out.write(f.str());
    out.commit();
  }

  if (opt.json) {
    nlohmann::json j;
    j["model"] = opt.model;
    j["robots"] = m.robots;
    j["rounds"] = T;
    j["roles"] = roles;
    if (exact) {
      nlohmann::json e, mean, sd, reached;
      for (std::size_t k = 0; k < roles.size(); ++k) mean[roles[k]] = exact->share_mean[k], sd[roles[k]] = exact->share_sd[k];
      for (StateId s = 0; s < m.state_count(); ++s) reached[m.state_name(s)] = exact->reached[static_cast<std::size_t>(s)];
      e["share_mean"] = mean;
      e["share_sd"] = sd;
      e["reached"] = reached;
      e["success_within"] = exact->success;
      e["failure_within"] = exact->failure;
      e["task_chain_states"] = exact->task_chain_states;
      e["allocation_chain_states"] = exact->allocation_chain_states;
      e["seconds"] = exact->seconds;
      j["exact"] = e;
    }
    if (sim) {
      nlohmann::json e, mean, sd, half, reached;
      for (std::size_t k = 0; k < roles.size(); ++k)
        mean[roles[k]] = sim->share_mean[k], sd[roles[k]] = sim->share_sd[k], half[roles[k]] = sim->share_half_width[k];
      for (StateId s = 0; s < m.state_count(); ++s) reached[m.state_name(s)] = sim->reached[static_cast<std::size_t>(s)];
      e["trials"] = sim->trials;
      e["seed"] = sim->seed;
      e["threads"] = sim->threads;
      e["confidence"] = sim->confidence;
      e["share_mean"] = mean;
      e["share_sd"] = sd;
      e["share_mean_half_width"] = half;
      e["reached_trials"] = reached;
      e["success_trials"] = sim->success;
      e["failure_trials"] = sim->failure;
      e["seconds"] = sim->seconds;
      j["monte_carlo"] = e;
    }
    if (field) {
      nlohmann::json e, share, closest;
      for (std::size_t k = 0; k < roles.size(); ++k) share[roles[k]] = field->share[k];
      for (StateId s = 0; s < m.state_count(); ++s)
        closest[m.state_name(s)] = {{"distance", field->closest_distance[static_cast<std::size_t>(s)]}, {"round", field->closest_round[static_cast<std::size_t>(s)]}};
      e["share"] = share;
      e["closest_approach"] = closest;
      e["seconds"] = field->seconds;
      j["mean_field"] = e;
    }
    std::cout << json_text(j) << "\n";
    return 0;
  }

  std::printf("%s%s: curves over %ld rounds, %d robots\n", opt.model.c_str(), m.name.empty() ? "" : (" \"" + m.name + "\"").c_str(), T, m.robots);
  if (exact)
    std::printf("  exact        task chain %d states, allocation chain %d states, %.2f s\n", exact->task_chain_states,
                exact->allocation_chain_states, exact->seconds);
  if (sim) std::printf("  monte carlo  %llu trials, seed %llu, %.2f s\n", static_cast<unsigned long long>(sim->trials), static_cast<unsigned long long>(sim->seed), sim->seconds);
  if (field) std::printf("  mean field   N -> infinity, %.3f s\n", field->seconds);
  const std::size_t stride = std::max<std::size_t>(1, rounds / 10);
  std::printf("\n  share of each role (mean; exact sd in parentheses)\n  %-8s", "round");
  for (const auto& role : roles) std::printf(" %-22s", role.c_str());
  std::printf("\n");
  for (std::size_t t = 0; t <= rounds; t += stride) {
    std::printf("  %-8zu", t);
    for (std::size_t k = 0; k < roles.size(); ++k) {
      std::string cell;
      char buf[64];
      if (exact) std::snprintf(buf, sizeof buf, "%.3f(%.3f)", exact->share_mean[k][t], exact->share_sd[k][t]), cell += buf;
      if (sim) std::snprintf(buf, sizeof buf, "%s%.3f", cell.empty() ? "" : " ", sim->share_mean[k][t]), cell += buf;
      if (field) std::snprintf(buf, sizeof buf, "%s%.3f", cell.empty() ? "" : " ", field->share[k][t]), cell += buf;
      std::printf(" %-22s", cell.c_str());
    }
    std::printf("\n");
    if (t + stride > rounds && t != rounds) t = rounds - stride;
  }
  if (exact || sim) {
    std::printf("\n  P(task state reached by round %ld)%s\n", T, exact && sim ? "   exact   monte carlo" : "");
    for (StateId s = 0; s < m.state_count(); ++s) {
      std::printf("  %-14s", m.state_name(s).c_str());
      if (exact) std::printf(" %9.6f", exact->reached[static_cast<std::size_t>(s)][rounds]);
      if (sim) std::printf(" %9.6f", static_cast<double>(sim->reached[static_cast<std::size_t>(s)][rounds]) / static_cast<double>(sim->trials));
      std::printf("\n");
    }
  }
  if (!opt.csv.empty()) std::printf("\n  wrote %s\n", opt.csv.c_str());
  return 0;
}

}  // namespace

void register_curves(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<CurvesOptions>();
  CLI::App* cmd = app.add_subcommand("curves", "Shares of each role and task progress per round: exact, Monte Carlo, mean field");
  cmd->add_option("model", opt->model, "Model file (mrsc/1 YAML)")->required();
  add_integer(cmd, "--robots", opt->robots, 1, kMaxRobots, "Number of robots N (overrides the file)");
  add_integer(cmd, "--rounds", opt->rounds, 0, 10'000'000, "Rounds to follow (default: the file's task.horizon, else 100)");
  cmd->add_option("--method", opt->methods, "exact, mc, meanfield or all (repeatable)")->capture_default_str();
  add_integer(cmd, "--trials", opt->trials, 1, 1'000'000'000'000LL, "Monte Carlo trials");
  add_integer(cmd, "--seed", opt->seed, 0, 9'223'372'036'854'775'807LL, "Monte Carlo seed (the same result for any --threads)");
  add_integer(cmd, "--threads", opt->threads, 0, 1 << 20, "Monte Carlo threads (0: every hardware thread; clamped as simulate's)");
  add_integer(cmd, "--max-states", opt->max_states, 1, 4'000'000'000LL, "Stop building an exact chain beyond this many states (exit 3)");
  cmd->add_option("--csv", opt->csv, "Also write every curve to this CSV file (long format)");
  cmd->add_flag("--json", opt->json, "Print one JSON object");
  add_run_options(cmd, opt->run, true);
  add_param_option(cmd, opt->run);
  cmd->callback([&run, opt] { run = [opt] { return run_curves(*opt); }; });
}

}  // namespace mrsc::cli
