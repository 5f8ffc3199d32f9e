// Parsing and checking of the Monte Carlo options (cli/SimulationArgs.hpp), one place for
// simulate and crosscheck; every bad value is an InputError naming the option (exit 2).
#include "SimulationArgs.hpp"

#include "Distributed.hpp"
#include "Output.hpp"

#include "mrsc/model/Errors.hpp"

#include <cstdio>
#include <limits>

namespace mrsc::cli {
mc::SimulationOptions to_simulation_options(const SimulationArgs& a) {
  mc::SimulationOptions o;
  if (a.trials && a.precision)
    throw InputError("--trials and --precision cannot be combined: give a number of trials, or a precision from which "
                     "the number of trials is computed");
  if (a.stop && !a.precision) throw InputError("--stop needs --precision (it chooses how --precision stops the run)");
  if (a.trials) {
    o.stop = mc::StopRule::Trials;
    o.trials = parse_integer("--trials", *a.trials, 1, mc::kMaxTrials, "an integer between 1 and 10^12");
  }
  if (a.precision) {
    o.precision = parse_real("--precision", *a.precision, "a number strictly between 0 and 1");
    if (!(o.precision > 0.0 && o.precision < 1.0)) bad_option("--precision", "a number strictly between 0 and 1", *a.precision);
    o.stop = mc::StopRule::Hoeffding;
    if (a.stop) {
      if (*a.stop == "paper")
        o.stop = mc::StopRule::Paper;
      else if (*a.stop != "hoeffding")
        bad_option("--stop", "'hoeffding' or 'paper'", *a.stop);
    }
  }
  if (a.confidence) {
    o.confidence = parse_real("--confidence", *a.confidence, "a number strictly between 0 and 1");
    if (!(o.confidence > 0.0 && o.confidence < 1.0)) bad_option("--confidence", "a number strictly between 0 and 1", *a.confidence);
  }
  if (a.interval) {
    auto method = mc::parse_interval_method(*a.interval);
    if (!method) bad_option("--interval", "'wilson' or 'clopper-pearson'", *a.interval);
    o.interval = *method;
  }
  if (a.seed)
    o.seed = parse_integer("--seed", *a.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                           "an integer between 0 and 2^64 - 1");
  if (a.threads) o.threads = static_cast<int>(parse_integer("--threads", *a.threads, 1, 1024, "an integer between 1 and 1024"));
  if (a.max_rounds)
    o.max_rounds = static_cast<int>(parse_integer("--max-rounds", *a.max_rounds, 1, mc::kMaxMaxRounds,
                                                  "an integer between 1 and " + std::to_string(mc::kMaxMaxRounds)));
  mc::validate(o);  // the combinations (e.g. a precision that needs more than 10^12 trials)
  return o;
}


std::string simulation_progress_text(const mc::SimulationProgress& p, const mc::SimulationOptions& o) {
  const auto ci = mc::proportion_interval(o.interval, p.successes, p.trials_done, o.confidence);
  std::string done = std::to_string(p.trials_done);
  if (p.trials_target) done += "/" + std::to_string(p.trials_target);
  char buf[256];
  std::snprintf(buf, sizeof buf, "simulate: %s trials, %.3g trials/s, P(success) %s [%s, %s]", done.c_str(),
                static_cast<double>(p.trials_done) / p.seconds, fixed(ci.estimate, 4).c_str(), fixed(ci.low, 4).c_str(),
                fixed(ci.high, 4).c_str());
  // Rank 0 sees its own trials only: say so rather than ask the others while they compute.
  if (dist::size() > 1) return std::string(buf) + " (rank 0's share; " + std::to_string(dist::size()) + " ranks)";
  return buf;
}

std::optional<long long> robots_option(const SimulationArgs& a) {
  if (!a.robots) return std::nullopt;
  return static_cast<long long>(parse_integer("--robots", *a.robots, 1, kMaxRobots, "an integer between 1 and 1000000"));
}

void add_simulation_options(CLI::App* cmd, const std::shared_ptr<SimulationArgs>& args) {
  // A text-valued option stored into one of the optional fields, parsed and checked in to_simulation_options().
  auto text = [&](const char* name, std::optional<std::string> SimulationArgs::*field, const char* value,
                  const std::string& help) {
    cmd->add_option_function<std::string>(
           name, [args, field](const std::string& v) { (*args).*field = v; }, help)
        ->type_name(value);
  };
  text("--trials", &SimulationArgs::trials, "N",
       "Number of trials, 1 .. 10^12 (default " + std::to_string(mc::kDefaultTrials) + "); not with --precision");
  text("--precision", &SimulationArgs::precision, "E",
       "Run n = ceil(ln(2/delta) / (2 E^2)) trials, delta = 1 - confidence, fixed in advance (Hoeffding): "
       "P(|estimate - p| >= E) <= delta, and the interval half-width is at most E");
  text("--stop", &SimulationArgs::stop, "RULE",
       "With --precision: 'hoeffding' (default, guaranteed) or 'paper': the dissertation's rule, stop when the "
       "estimate changes by less than E between checks " + std::to_string(mc::kPaperBatch) +
           " trials apart -- NO coverage guarantee");
  text("--confidence", &SimulationArgs::confidence, "C", "Confidence level of every interval, in (0, 1) (default 0.95)");
  text("--interval", &SimulationArgs::interval, "METHOD", "Interval for the probabilities: wilson (default) or clopper-pearson");
  text("--seed", &SimulationArgs::seed, "S",
       "Random seed, 0 .. 2^64-1 (default " + std::to_string(mc::kDefaultSeed) +
           "); the same seed gives the same results for any --threads, MPI ranks or --shard");
  text("--threads", &SimulationArgs::threads, "T",
       "Worker threads, 1 .. 1024 (default: all hardware threads); more than 4 x the hardware threads (here " +
           std::to_string(mc::max_threads()) + ") are clamped to that");
  text("--robots", &SimulationArgs::robots, "N", "Number of robots (overrides the model file's `robots`)");
  text("--max-rounds", &SimulationArgs::max_rounds, "K",
       "Cut a trial after K rounds and count it as a timeout (default " + std::to_string(mc::kDefaultMaxRounds) + ")");
}

}  // namespace mrsc::cli
