// A hash map from short integer sequences to values, for the round kernel's inner loops: keys live
// in one arena (no allocation per key), iteration follows insertion order, clear() keeps capacity.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace mrsc {

template <class Value>
class FlatKeyMap {
public:
  struct Entry {
    std::uint32_t offset, length;
    std::uint64_t hash;
    Value value;
  };

  // The value of `key`, inserted as Value(0) when new.
  Value& operator[](std::span<const std::uint32_t> key) {
    const std::uint64_t h = hash(key);
    if ((entries_.size() + 1) * 2 > slots_.size()) grow();
    std::size_t mask = slots_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      std::uint32_t slot = slots_[i];
      if (slot == kEmpty) {
        slots_[i] = static_cast<std::uint32_t>(entries_.size());
        Entry e{static_cast<std::uint32_t>(arena_.size()), static_cast<std::uint32_t>(key.size()), h, Value(0)};
        arena_.insert(arena_.end(), key.begin(), key.end());
        entries_.push_back(std::move(e));
        return entries_.back().value;
      }
      Entry& e = entries_[slot];
      if (e.hash == h && e.length == key.size() &&
          (key.empty() || std::memcmp(&arena_[e.offset], key.data(), key.size() * sizeof(std::uint32_t)) == 0))
        return e.value;
    }
  }
  Value& operator[](const std::vector<std::uint32_t>& key) { return (*this)[std::span<const std::uint32_t>(key)]; }

  std::span<const std::uint32_t> key(const Entry& e) const { return {arena_.data() + e.offset, e.length}; }
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }

  // Reused maps (the round kernel's) keep their table; when it is much bigger than what was put in
  // since the last clear, only the slots of those entries are emptied (found by probing), so that a
  // table grown by one big round does not make every later clear() pay for its size.
  void clear() {
    if (entries_.size() * 8 < slots_.size()) {
      const std::size_t mask = slots_.size() - 1;
      for (std::uint32_t k = 0; k < entries_.size(); ++k)
        for (std::size_t i = entries_[k].hash & mask;; i = (i + 1) & mask)
          if (slots_[i] == k) {
            slots_[i] = kEmpty;
            break;
          }
    } else {
      std::fill(slots_.begin(), slots_.end(), kEmpty);
    }
    entries_.clear();
    arena_.clear();
  }
  void swap(FlatKeyMap& other) noexcept {
    entries_.swap(other.entries_);
    arena_.swap(other.arena_);
    slots_.swap(other.slots_);
  }

private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;

  static std::uint64_t hash(std::span<const std::uint32_t> key) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ key.size();
    for (std::uint32_t x : key) {
      h ^= x;
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    return h;
  }
  void grow() {
    std::size_t n = slots_.empty() ? 16 : slots_.size() * 2;
    slots_.assign(n, kEmpty);
    for (std::uint32_t k = 0; k < entries_.size(); ++k) {
      for (std::size_t i = entries_[k].hash & (n - 1);; i = (i + 1) & (n - 1))
        if (slots_[i] == kEmpty) {
          slots_[i] = k;
          break;
        }
    }
  }

  std::vector<Entry> entries_;
  std::vector<std::uint32_t> arena_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace mrsc
