// The part file of `mrsc simulate --shard I/K`: one shard's integer counts with what `mrsc merge`
// needs to check that the parts belong to one run and to print that run's output from them alone.
#pragma once

#include "Distributed.hpp"
#include "SimulationReport.hpp"

#include "mrsc/montecarlo/Simulate.hpp"

#include <cstdint>
#include <string>

namespace mrsc::cli {

inline constexpr const char* kPartFormat = "mrsc-simulate-part/1";

struct SimulationPart {
  ModelSummary model;
  std::string digest;  // of the model as read (robots override included): FNV-1a 64 of its mrsc/1 text
  int robots = 0;
  mc::SimulationOptions options;  // seed, stop rule, trials or precision, confidence, interval, max rounds
  std::uint64_t planned = 0;      // trials of the whole run, every shard together
  dist::Shard shard;
  mc::TrialRange range;           // the shard's trial indices
  mc::TrialCounts counts;
  int threads = 0;                // worker threads, over the MPI ranks that ran the shard
  bool interrupted = false;       // stopped before the shard's trials were done
  std::string stopped_by;
};

// The digest of a model's text (write_model_yaml): equal texts, equal digests.
std::string model_digest(const Model& model);

// The part as one JSON document (what --shard prints or writes to --out).
std::string part_text(const SimulationPart& part);
// Reads a part file; InputError naming `path` and what is wrong with it.
SimulationPart read_part(const std::string& path, std::uint64_t max_bytes);

}  // namespace mrsc::cli
