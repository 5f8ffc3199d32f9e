// The ranks of an MPI job and the shards of a job array (cli/Distributed.hpp). Trial i draws from
// trial_stream(seed, i) on whichever rank or shard runs it, and counts are integers summed exactly,
// so a seed gives the same numbers however the trials are split.
#include "Distributed.hpp"

#include "Mpi.hpp"
#include "Output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace mrsc::cli::dist {
namespace {

// The job size an MPI launcher (mpirun, mpiexec, srun --mpi=pmi2/pmix) announced, or 0 when none
// started this process: mrsc starts MPI only then, so that a plain run never pays for MPI_Init.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  if (std::getenv("PMIX_RANK")) return 1;  // size unknown until MPI starts
  return 0;
}

int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

std::optional<Failure> g_agreed;
std::uint64_t g_position = 0;

}  // namespace

void start(int& argc, char**& argv) {
  const int announced = launcher_size();
  if (announced == 0) return;
  if (!mpi::built_with_mpi()) {
    if (announced > 1) {
      // Every process would do the whole run and print it: refuse, said once (by rank 0).
      if (launcher_rank() != 0) ::dup2(::open("/dev/null", O_WRONLY), 2);
      throw InputError("an MPI launcher started " + std::to_string(announced) +
                       " processes, but this mrsc was built without MPI (-DMRSC_MPI=OFF or MPI not found): each would "
                       "do the whole run. Rebuild with Open MPI (apt-get install libopenmpi-dev openmpi-bin), or split "
                       "the run with --shard I/K and `mrsc merge` (docs/scaling.md)");
    }
    return;
  }
  mpi::init(argc, argv);
  if (mpi::rank() != 0) {
    // Only rank 0 prints results; the others' stdout would repeat them.
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1);
  }
}

void stop() { mpi::finalize(); }

int rank() { return mpi::rank(); }
int size() { return mpi::size(); }

std::optional<Failure> agree(const Failure& mine) {
  if (size() == 1) return mine.code ? std::optional<Failure>(mine) : std::nullopt;
  // One word orders the failures by (position, rank); no failure is the largest word.
  constexpr std::uint64_t none = ~std::uint64_t{0};
  const auto ranks = static_cast<std::uint64_t>(size());
  std::vector<std::uint64_t> lowest{mine.code ? g_position * ranks + static_cast<std::uint64_t>(rank()) : none};
  mpi::allreduce(lowest, mpi::Op::Min);
  if (lowest[0] == none) return std::nullopt;
  const int reporter = static_cast<int>(lowest[0] % ranks);
  // The failing rank's code and messages, to every rank (rank 0 prints them).
  std::string packed;
  if (rank() == reporter) packed = std::to_string(mine.code) + '\n' + mine.text + '\0' + mine.json;
  mpi::broadcast(packed, reporter);
  Failure f;
  f.rank = reporter;
  const std::size_t nl = packed.find('\n'), nul = packed.find('\0');
  f.code = std::atoi(packed.substr(0, nl).c_str());
  f.text = packed.substr(nl + 1, nul - nl - 1);
  f.json = packed.substr(nul + 1);
  g_agreed = f;
  return f;
}

const std::optional<Failure>& agreed_failure() { return g_agreed; }

void set_failure_position(std::uint64_t position) { g_position = position; }

std::vector<std::string> gather(const std::string& text) { return mpi::gather(text, 0); }

void require_single_process(const std::string& command) {
  if (size() > 1)
    throw InputError("mrsc " + command + " does not share its work between MPI processes (simulate, crosscheck, synth --evaluator mc and sweep do): "
                     "run it without mpirun, or with -np 1; it was started as " + std::to_string(size()) + " processes");
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::string expected = "I/K with 0 <= I < K <= " + std::to_string(kMaxShards) + " (e.g. 0/4 .. 3/4)";
  if (slash == std::string::npos) throw InputError("--shard must be " + expected + ", got '" + text + "'");
  Shard s;
  s.count = parse_integer("--shard", text.substr(slash + 1), 1, kMaxShards, expected);
  s.index = parse_integer("--shard", text.substr(0, slash), 0, kMaxShards - 1, expected);
  if (s.index >= s.count) throw InputError("--shard must be " + expected + ", got '" + text + "' (I counts from 0)");
  return s;
}

mc::TrialRange JobDistribution::part(mc::TrialRange all, bool ordered_stop_rule) {
  if (ordered_stop_rule && (!shard_.whole() || size() > 1))
    throw InputError("--stop paper decides when to stop from the trials in index order, so it cannot be split " +
                     std::string(shard_.whole() ? "between MPI processes" : "into shards") +
                     ": use --trials or --precision (Hoeffding), or run it in one process");
  planned_ = all.size();
  shard_range_ = mc::split_range(all, shard_.index, shard_.count);
  return mc::split_range(shard_range_, static_cast<std::uint64_t>(rank()), static_cast<std::uint64_t>(size()));
}

void JobDistribution::combine(mc::TrialCounts& counts, mc::RunFlags& flags) {
  if (size() == 1) {
    counts_ = counts;
    return;
  }
  // Another rank may have failed instead of finishing its trials: learn it here rather than wait.
  if (auto failed = agree({})) {
    if (failed->code == 3 || failed->code == 130) {
      std::string message = failed->text;
      if (message.rfind("error: ", 0) == 0) message.erase(0, 7);
      throw StoppedError(failed->code == 130 ? StoppedError::Why::Signal : StoppedError::Why::TimeLimit, message);
    }
    throw RankFailure(*failed);
  }
  const int states = static_cast<int>(counts.reached.size());
  std::vector<std::uint64_t> words = counts.to_words();
  words.push_back(static_cast<std::uint64_t>(flags.threads));
  words.push_back(flags.interrupted ? 1 : 0);
  words.push_back(flags.interrupted_by_signal ? 1 : 0);
  mpi::allreduce(words, mpi::Op::Sum);
  flags.interrupted_by_signal = words.back() != 0;
  words.pop_back();
  flags.interrupted = words.back() != 0;
  words.pop_back();
  flags.threads = static_cast<int>(words.back());
  words.pop_back();
  counts = mc::TrialCounts::from_words(words, states);
  counts_ = counts;
}

}  // namespace mrsc::cli::dist
