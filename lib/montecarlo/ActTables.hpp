// Step 4 of a folded round where the action depends on the messages: one alias table per deferred
// context for the round's Cr, kept per message set met so that a repeated Cr costs one comparison.
#pragma once

#include "mrsc/montecarlo/CompiledModel.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mrsc::mc {

// A cache of one trial runner (not shared between threads). Its contents depend on the model and
// Cr only, so which sets it holds never changes a result.
class ActTables {
public:
  explicit ActTables(const CompiledModel& model) : model_(&model) {}

  // The tables of every deferred context for the message set `cr`: context k's cells are
  // cells()[b[k] .. b[k + 1]) with b the returned pointer, valid until the next call.
  const std::uint32_t* for_messages(std::uint64_t cr) {
    if (last_ != kNone && cr == last_cr_) return begins_.data() + last_;
    return find(cr);
  }
  const AliasCell* cells() const { return cells_.data(); }

private:
  static constexpr std::size_t kNone = ~std::size_t{0};
  const std::uint32_t* find(std::uint64_t cr);

  const CompiledModel* model_;
  std::unordered_map<std::uint64_t, std::size_t> sets_;  // Cr -> its first entry in begins_
  std::vector<std::uint32_t> begins_;
  std::vector<AliasCell> cells_;
  std::uint64_t last_cr_ = 0;
  std::size_t last_ = kNone;
};

}  // namespace mrsc::mc
