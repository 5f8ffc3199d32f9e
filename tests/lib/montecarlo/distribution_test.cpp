// A run's trials split between processes (lib/montecarlo/TrialCounts.hpp): the pieces cover the
// trials exactly, counts survive their word form, and pieces run apart add up to the whole run.
#include "support/AliasingModels.hpp"

#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/montecarlo/TrialCounts.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace mrsc;
using namespace mrsc::mc;

namespace {

// Piece `index` of `count`, its counts kept: what a shard of `mrsc simulate --shard` does.
class Piece final : public TrialDistribution {
public:
  Piece(std::uint64_t index, std::uint64_t count) : index_(index), count_(count) {}
  TrialRange part(TrialRange all, bool) override { return split_range(all, index_, count_); }
  void combine(TrialCounts& counts, RunFlags& flags) override {
    kept = counts;
    threads = flags.threads;
  }
  TrialCounts kept;
  int threads = 0;

private:
  std::uint64_t index_, count_;
};

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

}  // namespace

TEST_CASE("split_range cuts a range into contiguous pieces that differ by one trial at most", "[montecarlo][distribution]") {
  for (std::uint64_t first : {0ULL, 17ULL})
    for (std::uint64_t n : {0ULL, 1ULL, 5ULL, 1000ULL, 1'000'000'000'000ULL})
      for (std::uint64_t k : {1ULL, 2ULL, 3ULL, 7ULL, 64ULL}) {
        INFO(first << " + " << n << " in " << k);
        const TrialRange all{first, first + n};
        std::uint64_t at = first, smallest = n, largest = 0;
        for (std::uint64_t i = 0; i < k; ++i) {
          const TrialRange p = split_range(all, i, k);
          CHECK(p.first == at);
          at = p.last;
          smallest = std::min(smallest, p.size());
          largest = std::max(largest, p.size());
        }
        CHECK(at == all.last);
        CHECK(largest - smallest <= 1);
      }
}

TEST_CASE("counts summed word by word, as MPI sums them, equal counts added, 128-bit sums included", "[montecarlo][distribution]") {
  const int states = 3;
  std::vector<TrialCounts> parts;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    TrialCounts c(states);
    c.trials = 10 * k;
    c.successes = 4 * k;
    c.ended = 7 * k;
    c.rounds_sum = (static_cast<u128>(k) << 70) + 0xffffffffULL;  // limbs that carry when summed
    c.rounds_squares = (static_cast<u128>(0xffffffffffffffffULL) << 40) * k;
    c.rounds_simulated = 99 * k;
    c.reached = {k, 2 * k, 3 * k};
    c.ended_in = {0, 0, 4 * k};
    parts.push_back(c);
  }
  TrialCounts added(states);
  std::vector<std::uint64_t> words(TrialCounts::word_count(states), 0);
  for (const TrialCounts& c : parts) {
    added.add(c);
    const auto w = c.to_words();
    REQUIRE(w.size() == words.size());
    for (std::size_t i = 0; i < w.size(); ++i) words[i] += w[i];
    const TrialCounts back = TrialCounts::from_words(w, states);
    CHECK((back.rounds_sum == c.rounds_sum && back.rounds_squares == c.rounds_squares));
  }
  const TrialCounts summed = TrialCounts::from_words(words, states);
  CHECK(summed.trials == added.trials);
  CHECK(summed.successes == added.successes);
  CHECK(summed.ended == added.ended);
  CHECK(summed.rounds_simulated == added.rounds_simulated);
  CHECK((summed.rounds_sum == added.rounds_sum));
  CHECK((summed.rounds_squares == added.rounds_squares));
  CHECK(summed.reached == added.reached);
  CHECK(summed.ended_in == added.ended_in);
}

TEST_CASE("pieces of a run simulated apart add up to the whole run, bit for bit", "[montecarlo][distribution]") {
  const Model m = test::internal_state(3);
  SimulationOptions o;
  o.trials = 12345;
  o.seed = 77;
  o.max_rounds = 4;  // timeouts too
  o.threads = 1;
  const SimulationResult whole = simulate(m, o);
  REQUIRE(whole.timeouts > 0);
  for (std::uint64_t k : {2ULL, 5ULL}) {
    INFO("K = " << k);
    TrialCounts total(m.state_count());
    for (std::uint64_t i = 0; i < k; ++i) {
      Piece piece(i, k);
      SimulationOptions po = o;
      po.threads = static_cast<int>(1 + i % 3);
      po.distribution = &piece;
      const SimulationResult part = simulate(m, po);
      CHECK(part.trials == split_range({0, o.trials}, i, k).size());
      total.add(piece.kept);
    }
    const SimulationResult merged = summarize(total, m.robots, o);
    CHECK(merged.trials == whole.trials);
    CHECK(merged.successes == whole.successes);
    CHECK(merged.failures == whole.failures);
    CHECK(merged.timeouts == whole.timeouts);
    CHECK(merged.rounds_simulated == whole.rounds_simulated);
    CHECK(merged.reached == whole.reached);
    CHECK(merged.ended_in == whole.ended_in);
    CHECK(bits(merged.p_success.low) == bits(whole.p_success.low));
    CHECK(bits(merged.p_success.high) == bits(whole.p_success.high));
    CHECK(bits(merged.rounds.mean) == bits(whole.rounds.mean));
    CHECK(bits(merged.rounds.high) == bits(whole.rounds.high));
  }
}
