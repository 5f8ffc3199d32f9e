// How much memory a chain build may use before it stops with a LimitError instead of meeting the OOM
// killer: a share of the machine's (or the container's) memory, and the estimate to compare with it.
#pragma once

#include <cstdint>

namespace mrsc {

// Bytes of physical memory available to this process: the smaller of the machine's RAM and a cgroup
// limit (memory.max, cgroup v2) when one is set; 0 when neither can be read.
std::uint64_t physical_memory_bytes();

// The default budget of a chain build: 60% of physical_memory_bytes() (the solver needs room too),
// or 0 (no budget) when that is unknown.
std::uint64_t default_chain_memory_budget();

// Bytes a chain of `states` states and `transitions` transitions holds, per BuildOptions' layout:
// scalar_bytes per probability (including heap limbs for rationals), key_words 32-bit words per
// state key; vectors' spare capacity included (they grow by doubling).
std::uint64_t chain_memory_estimate(std::uint64_t states, std::uint64_t transitions, std::uint64_t key_words,
                                    std::uint64_t scalar_bytes);

}  // namespace mrsc
