// TrialCounts arithmetic and its word form (lib/montecarlo/TrialCounts.hpp), and the split of a
// trial range into contiguous pieces.
#include "mrsc/montecarlo/TrialCounts.hpp"

#include "mrsc/model/Errors.hpp"

#include <stdexcept>

namespace mrsc::mc {
namespace {

constexpr std::size_t kScalars = 7;  // trials .. ended, rounds_simulated
constexpr std::size_t kLimbs = 4;    // 32-bit limbs of one 128-bit sum

void put_limbs(std::vector<std::uint64_t>& w, u128 x) {
  for (std::size_t i = 0; i < kLimbs; ++i) w.push_back(static_cast<std::uint64_t>(x >> (32 * i)) & 0xffffffffULL);
}

// The limbs were summed over processes, each sum below 2^64: carry them back into one number.
u128 take_limbs(const std::uint64_t* limb) {
  u128 x = 0;
  for (std::size_t i = kLimbs; i-- > 0;) x += static_cast<u128>(limb[i]) << (32 * i);
  return x;
}

}  // namespace

void TrialCounts::add(const TrialCounts& o) {
  trials += o.trials;
  successes += o.successes;
  failures += o.failures;
  timeouts += o.timeouts;
  stuck += o.stuck;
  ended += o.ended;
  rounds_sum += o.rounds_sum;
  rounds_squares += o.rounds_squares;
  rounds_simulated += o.rounds_simulated;
  if (reached.size() < o.reached.size()) reached.resize(o.reached.size(), 0);
  if (ended_in.size() < o.ended_in.size()) ended_in.resize(o.ended_in.size(), 0);
  for (std::size_t i = 0; i < o.reached.size(); ++i) reached[i] += o.reached[i];
  for (std::size_t i = 0; i < o.ended_in.size(); ++i) ended_in[i] += o.ended_in[i];
}

std::size_t TrialCounts::word_count(int states) { return kScalars + 2 * kLimbs + 2 * static_cast<std::size_t>(states); }

std::vector<std::uint64_t> TrialCounts::to_words() const {
  std::vector<std::uint64_t> w{trials, successes, failures, timeouts, stuck, ended, rounds_simulated};
  put_limbs(w, rounds_sum);
  put_limbs(w, rounds_squares);
  w.insert(w.end(), reached.begin(), reached.end());
  w.insert(w.end(), ended_in.begin(), ended_in.end());
  return w;
}

TrialCounts TrialCounts::from_words(const std::vector<std::uint64_t>& w, int states) {
  if (w.size() != word_count(states)) throw std::logic_error("TrialCounts::from_words: wrong number of words");
  TrialCounts c(states);
  c.trials = w[0];
  c.successes = w[1];
  c.failures = w[2];
  c.timeouts = w[3];
  c.stuck = w[4];
  c.ended = w[5];
  c.rounds_simulated = w[6];
  c.rounds_sum = take_limbs(&w[kScalars]);
  c.rounds_squares = take_limbs(&w[kScalars + kLimbs]);
  const std::size_t n = static_cast<std::size_t>(states), at = kScalars + 2 * kLimbs;
  for (std::size_t i = 0; i < n; ++i) {
    c.reached[i] = w[at + i];
    c.ended_in[i] = w[at + n + i];
  }
  return c;
}

TrialRange split_range(TrialRange all, std::uint64_t index, std::uint64_t count) {
  if (count == 0 || index >= count) throw std::logic_error("split_range: piece out of range");
  const u128 n = all.size();
  auto at = [&](std::uint64_t k) { return all.first + static_cast<std::uint64_t>(n * k / count); };
  return {at(index), at(index + 1)};
}

}  // namespace mrsc::mc
