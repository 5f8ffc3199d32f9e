// Builds and keeps ActTables' per-Cr step 4 tables (the issue-10 design "an Act table per round
// keyed on the message set, rebuilt only when it changes").
#include "mrsc/montecarlo/ActTables.hpp"

#include "mrsc/montecarlo/RoundFold.hpp"

namespace mrsc::mc {
namespace {
constexpr std::size_t kMaxCells = 1 << 22;  // past this the cache starts again (64 MB of cells)
}

const std::uint32_t* ActTables::find(std::uint64_t cr) {
  auto it = sets_.find(cr);
  if (it == sets_.end()) {
    if (cells_.size() > kMaxCells) {
      sets_.clear();
      begins_.clear();
      cells_.clear();
    }
    const std::size_t first = begins_.size();
    for (std::size_t k = 0; k < model_->deferred.size(); ++k) {
      begins_.push_back(static_cast<std::uint32_t>(cells_.size()));
      build_act_table(*model_, k, cr, cells_);
    }
    begins_.push_back(static_cast<std::uint32_t>(cells_.size()));
    it = sets_.emplace(cr, first).first;
  }
  last_cr_ = cr;
  last_ = it->second;
  return begins_.data() + last_;
}

}  // namespace mrsc::mc
