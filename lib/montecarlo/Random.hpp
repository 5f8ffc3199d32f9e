// The random streams of the Monte Carlo engine: SplitMix64 seeding xoshiro256** (Blackman & Vigna).
// A trial's stream depends on (seed, trial index) only, which makes results independent of --threads.
#pragma once

#include <cstdint>

namespace mrsc::mc {

// The SplitMix64 finaliser: a bijection on 64-bit words that mixes every input bit into every output bit.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class SplitMix64 {
public:
  explicit constexpr SplitMix64(std::uint64_t state) : state_(state) {}
  constexpr std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return mix64(state_);
  }

private:
  std::uint64_t state_;
};

// xoshiro256**: fast, 256 bits of state, passes BigCrush; the generator of every trial.
class Xoshiro256 {
public:
  explicit Xoshiro256(std::uint64_t seed) {
    SplitMix64 sm(seed);
    for (auto& w : s_) w = sm.next();
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;  // the one state xoshiro must avoid
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1) with 53 random bits: every double k / 2^53.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // True with probability p. p >= 1 needs no draw (uniform01() < 1 always), which keeps
  // deterministic rules cheap; p <= 0 never fires.
  bool bernoulli(double p) {
    if (p >= 1.0) return true;
    return uniform01() < p;
  }

  // Uniform on {0, ..., n - 1}, n >= 1, without bias (Lemire 2019, multiply and reject).
  std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

// The stream of trial `trial` of a run with seed `seed`. Both words go through the mixer so that
// neighbouring seeds and neighbouring trial indices give unrelated streams.
inline std::uint64_t seed_word(std::uint64_t seed) { return mix64(seed ^ 0x6A09E667F3BCC909ULL); }
inline Xoshiro256 trial_stream_of_word(std::uint64_t seed_word, std::uint64_t trial) {
  return Xoshiro256(mix64(seed_word ^ mix64(trial + 0xBB67AE8584CAA73BULL)));
}
inline Xoshiro256 trial_stream(std::uint64_t seed, std::uint64_t trial) { return trial_stream_of_word(seed_word(seed), trial); }

}  // namespace mrsc::mc
