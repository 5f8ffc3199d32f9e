// Count vectors packed into few 32-bit words, for the keys of the round kernel's maps and of the
// builder's state index: shorter keys are hashed, compared and copied faster.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrsc {

// A count vector (one count per class, each at most the number of robots N) as `words` words:
// bit_width(N) bits per count, as many counts per word as fit whole, so that adding two packed
// vectors word by word adds their counts (no sum of counts exceeds N, so no carry crosses from one
// count into the next). A key of 9 words at 8 classes and 10 robots becomes 2 words. Above 16 bits
// a count has a word of its own. Packing is one to one, so packed keys are equal exactly when the
// count vectors are.
struct CountPacking {
  std::size_t words = 0;
  std::vector<std::uint32_t> word_of, shift_of;  // per class
  std::uint32_t mask = 0;
  void set(std::size_t classes, std::uint32_t robots) {
    const int bits = std::max(1, static_cast<int>(std::bit_width(robots)));
    const std::size_t per = bits > 16 ? 1 : static_cast<std::size_t>(32 / bits);
    const int b = per == 1 ? 0 : bits;
    mask = per == 1 ? ~0u : (1u << bits) - 1u;
    words = (classes + per - 1) / per;
    word_of.resize(classes);
    shift_of.resize(classes);
    for (std::size_t c = 0; c < classes; ++c) {
      word_of[c] = static_cast<std::uint32_t>(c / per);
      shift_of[c] = static_cast<std::uint32_t>((c % per) * static_cast<std::size_t>(b));
    }
  }
  void pack(const std::uint32_t* counts, std::uint32_t* into) const {
    std::fill(into, into + words, 0u);
    for (std::size_t c = 0; c < word_of.size(); ++c) into[word_of[c]] |= counts[c] << shift_of[c];
  }
  void unpack(const std::uint32_t* packed, std::uint32_t* counts) const {
    for (std::size_t c = 0; c < word_of.size(); ++c) counts[c] = (packed[word_of[c]] >> shift_of[c]) & mask;
  }
};

}  // namespace mrsc
