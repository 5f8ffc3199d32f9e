// A hash map from short integer sequences to values, for the round kernel's inner loops: keys live
// in one arena (no allocation per key), iteration follows insertion order, clear() keeps capacity.
#pragma once

#include "mrsc/util/HugePages.hpp"

#include <algorithm>
#include <cstdint>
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
    const std::size_t mask = slots_.size() - 1;
    const std::uint64_t tag = h & kTagMask;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      const std::uint64_t slot = slots_[i];
      if (slot == kEmpty) return insert(i, h, key);
      if ((slot & kTagMask) == tag) {  // the hash's high half matches: only then is the entry read
        Entry& e = entries_[slot & kIndexMask];
        if (e.hash == h && equal(e, key)) return e.value;
      }
    }
  }
  Value& operator[](const std::vector<std::uint32_t>& key) { return (*this)[std::span<const std::uint32_t>(key)]; }

  // The value of `key`, or null when it is absent (nothing is inserted). The pointer is valid until
  // the next insertion.
  Value* find(std::span<const std::uint32_t> key) {
    if (slots_.empty()) return nullptr;
    const std::uint64_t h = hash(key);
    const std::size_t mask = slots_.size() - 1;
    const std::uint64_t tag = h & kTagMask;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
      const std::uint64_t slot = slots_[i];
      if (slot == kEmpty) return nullptr;
      if ((slot & kTagMask) == tag) {
        Entry& e = entries_[slot & kIndexMask];
        if (e.hash == h && equal(e, key)) return &e.value;
      }
    }
  }

  std::span<const std::uint32_t> key(const Entry& e) const { return {arena_.data() + e.offset, e.length}; }
  const BigVector<Entry>& entries() const { return entries_; }
  BigVector<Entry>& entries() { return entries_; }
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
          if ((slots_[i] & kIndexMask) == k) {
            slots_[i] = kEmpty;
            break;
          }
    } else {
      std::fill(slots_.begin(), slots_.end(), kEmpty);
    }
    entries_.clear();
    used_ = 0;
  }
  void swap(FlatKeyMap& other) noexcept {
    entries_.swap(other.entries_);
    arena_.swap(other.arena_);
    slots_.swap(other.slots_);
    std::swap(used_, other.used_);
  }

private:
  // A slot holds the entry's index in its low half and the high half of the key's hash in its high
  // half, so that a probe past another key's slot does not read that key's entry (a cache miss in
  // the chain builder's big state index). The low bits of the hash give the slot's position.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::uint64_t kIndexMask = 0xffffffffull;
  static constexpr std::uint64_t kTagMask = ~kIndexMask;

  // A new key at slot i (kept out of operator[] so that the lookup inlines into the kernel's loops).
  [[gnu::noinline]] Value& insert(std::size_t i, std::uint64_t h, std::span<const std::uint32_t> key) {
    slots_[i] = (h & kTagMask) | static_cast<std::uint32_t>(entries_.size());
    const std::size_t at = used_;
    if (at + key.size() > arena_.size()) arena_.resize(std::max(2 * arena_.size(), at + key.size() + 64));
    std::copy(key.begin(), key.end(), arena_.begin() + static_cast<std::ptrdiff_t>(at));
    used_ += key.size();
    entries_.push_back(Entry{static_cast<std::uint32_t>(at), static_cast<std::uint32_t>(key.size()), h, Value(0)});
    return entries_.back().value;
  }

  bool equal(const Entry& e, std::span<const std::uint32_t> key) const {
    if (e.length != key.size()) return false;
    const std::uint32_t* a = arena_.data() + e.offset;  // keys are short: a loop beats a call to memcmp
    for (std::size_t i = 0; i < key.size(); ++i)
      if (a[i] != key[i]) return false;
    return true;
  }

  // Two words per multiplication (the keys are counts: small numbers in many words), then a final
  // mix so that both the low bits (the position) and the high ones (the tag) depend on every word.
  static std::uint64_t hash(std::span<const std::uint32_t> key) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ key.size();
    std::size_t i = 0;
    for (; i + 1 < key.size(); i += 2) {
      h ^= static_cast<std::uint64_t>(key[i]) | static_cast<std::uint64_t>(key[i + 1]) << 32;
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    if (i < key.size()) {
      h ^= key[i];
      h *= 0xff51afd7ed558ccdull;
    }
    h ^= h >> 29;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 32;
    return h;
  }
  [[gnu::noinline]] void grow() {
    const std::size_t n = slots_.empty() ? 16 : slots_.size() * 2;
    slots_.assign(n, kEmpty);
    for (std::uint32_t k = 0; k < entries_.size(); ++k) {
      for (std::size_t i = entries_[k].hash & (n - 1);; i = (i + 1) & (n - 1))
        if (slots_[i] == kEmpty) {
          slots_[i] = (entries_[k].hash & kTagMask) | k;
          break;
        }
    }
  }

  // Past 1 MB in huge pages (HugePages.hpp): the apply stage's memo and the chain's state index grow
  // to tens of MB by doubling, and each doubling's fresh 4 KB pages cost a fault apiece.
  BigVector<Entry> entries_;
  BigVector<std::uint32_t> arena_;  // keys, back to back; its size is its capacity (used_ of it in use)
  std::size_t used_ = 0;
  BigVector<std::uint64_t> slots_;
};

}  // namespace mrsc
