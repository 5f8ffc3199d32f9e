// Physical memory and the chain's memory estimate (verifier/chain/MemoryBudget.hpp).
#include "mrsc/verifier/chain/MemoryBudget.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mrsc {

std::uint64_t physical_memory_bytes() {
  std::uint64_t ram = 0;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) ram = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  std::ifstream f("/sys/fs/cgroup/memory.max");
  std::string v;
  if (f >> v && v != "max") {
    try {
      const std::uint64_t limit = std::stoull(v);
      if (limit > 0) ram = ram == 0 ? limit : std::min(ram, limit);
    } catch (...) {
      // unreadable: keep the machine's figure
    }
  }
  return ram;
}

std::uint64_t default_chain_memory_budget() { return physical_memory_bytes() / 10 * 6; }

std::uint64_t chain_memory_estimate(std::uint64_t states, std::uint64_t transitions, std::uint64_t key_words,
                                    std::uint64_t scalar_bytes) {
  // Per state: the hash index (key, slot, control bytes, at load <= 1/2), the counts, the row starts
  // of the six per-state arrays, the one-round success and failure probabilities.
  const std::uint64_t per_state = 2 * (4 * key_words + 16) + 4 * key_words + 6 * 8 + 2 * scalar_bytes + 4;
  // Per transition: target index and probability.
  const std::uint64_t per_transition = 4 + scalar_bytes;
  // Vectors grow by doubling, so up to half of their capacity can be spare.
  return (states * per_state + transitions * per_transition) / 2 * 3;
}

}  // namespace mrsc
