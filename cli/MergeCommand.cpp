// `mrsc merge PART...`: the part files of `mrsc simulate --shard I/K` (a job array) added up into the
// output of the whole run, exactly as one process prints it; parts of different runs are refused.
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"
#include "SimulationPart.hpp"
#include "SimulationReport.hpp"

#include "mrsc/model/Errors.hpp"

#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace mrsc::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> parts;
  bool json = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

std::string shard_name(const SimulationPart& p) { return std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count); }

// Refuses `p` (read from `file`) unless it is a part of the run `first` (from `first_file`) is of.
void require_same_run(const SimulationPart& first, const std::string& first_file, const SimulationPart& p, const std::string& file) {
  auto differ = [&](const std::string& what, const std::string& here, const std::string& there) {
    if (here != there)
      throw InputError(file + ": shard " + shard_name(p) + " has " + what + " " + here + ", but " + first_file + " has " + there +
                       ": parts of different runs cannot be merged");
  };
  auto num = [](auto x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
  };
  differ("robots", num(p.robots), num(first.robots));  // before the digest, which covers it too
  differ("model digest", p.digest, first.digest);
  differ("seed", num(p.options.seed), num(first.options.seed));
  differ("max rounds", num(p.options.max_rounds), num(first.options.max_rounds));
  differ("stop rule", std::string(mc::stop_rule_name(p.options.stop)), std::string(mc::stop_rule_name(first.options.stop)));
  differ("precision", num(p.options.precision), num(first.options.precision));
  differ("confidence", num(p.options.confidence), num(first.options.confidence));
  differ("interval", std::string(mc::method_name(p.options.interval)), std::string(mc::method_name(first.options.interval)));
  differ("planned trials", num(p.planned), num(first.planned));
  differ("shard count", num(p.shard.count), num(first.shard.count));
}

int run_merge(const MergeArgs& args) {
  const std::uint64_t max_bytes = max_input_bytes(*args.run);
  std::map<std::uint64_t, std::pair<SimulationPart, std::string>> by_index;  // shard index -> (part, file)
  const SimulationPart* first = nullptr;
  std::string first_file;
  for (const std::string& file : args.parts) {
    SimulationPart p = read_part(file, max_bytes);
    if (first) require_same_run(*first, first_file, p, file);
    if (p.interrupted || p.counts.trials != p.range.size())
      throw InputError(file + ": shard " + shard_name(p) + " is incomplete (" + std::to_string(p.counts.trials) + " of its " +
                       std::to_string(p.range.size()) + " trials" + (p.interrupted ? ", stopped: " + p.stopped_by : "") +
                       "): run that shard again");
    const std::uint64_t index = p.shard.index;
    if (auto it = by_index.find(index); it != by_index.end())
      throw InputError(file + ": shard " + shard_name(p) + " is given twice (also " + it->second.second + ")");
    auto [it, inserted] = by_index.emplace(index, std::make_pair(std::move(p), file));
    if (!first) {
      first = &it->second.first;
      first_file = file;
    }
  }
  const std::uint64_t count = first->shard.count;
  std::string missing;
  std::uint64_t listed = 0;
  for (std::uint64_t i = 0; i < count && listed < 10; ++i)
    if (!by_index.count(i)) {
      missing += (listed++ ? ", " : "") + std::to_string(i) + "/" + std::to_string(count);
    }
  if (!missing.empty())
    throw InputError("missing shard" + std::string(by_index.size() + 1 < count ? "s " : " ") + missing +
                     (count - by_index.size() > listed ? ", ..." : "") + " of the " + std::to_string(count) + " (" +
                     std::to_string(by_index.size()) + " given): merge needs every part of the run");

  // Shard 0's model path and summary: what the single run, given that path, prints.
  const SimulationPart& base = by_index.begin()->second.first;
  mc::TrialCounts total(base.model.state_count());
  int threads = 0;
  for (const auto& [index, entry] : by_index) {
    total.add(entry.first.counts);
    threads += entry.first.threads;
  }
  mc::SimulationResult r = mc::summarize(total, base.robots, base.options);
  r.threads = threads;
  if (args.json)
    print_simulation_json(base.model, r);
  else
    print_simulation_text(base.model, r);
  return 0;
}

}  // namespace

void register_merge(CLI::App& app, Runner& run) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Add up the part files of `mrsc simulate --shard I/K` into the output of the whole run, exactly as one "
               "process prints it (a job array without MPI; docs/scaling.md)");
  cmd->add_option("parts", args->parts, "Part files, one per shard, in any order")->required();
  add_run_options(cmd, args->run, false);
  cmd->add_flag("--json", args->json, "Print the results as one JSON object, as `mrsc simulate --json` does");
  cmd->callback([&run, args] { run = [args] { return run_merge(*args); }; });
}

}  // namespace mrsc::cli
