// An allocator and a std::pmr resource for big arrays (the chain's transitions, FlatKeyMap, the memo's
// arena): past 1 MB mapped in 2 MB-aligned memory advised for huge pages, since first touches of 4 KB pages cost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <memory_resource>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mrsc {

namespace huge_pages {
inline constexpr std::size_t kPage = std::size_t{2} << 20;  // a transparent huge page on x86-64 and arm64
inline constexpr std::size_t kFrom = std::size_t{1} << 20;  // smaller arrays stay with the heap

// Measured on the development VM (docs/performance.md): the first write to a fresh 4 KB page costs
// about 16 µs there, the same 4 KB inside a fresh 2 MB page about 0.3 µs; a chain of 1 M
// transitions touches some 25 MB of fresh pages while its arrays double. Huge pages need the range
// 2 MB-aligned, which malloc's mappings are not (they start 16 bytes into a 4 KB page), hence our
// own mapping. Linux's default setting ("madvise") gives huge pages only where asked; where they
// are refused or not supported the memory is ordinary pages, its contents the same.
#if defined(__linux__) && defined(MADV_HUGEPAGE)
inline void* map(std::size_t bytes) {
  const std::size_t len = (bytes + kPage - 1) & ~(kPage - 1);
  void* raw = ::mmap(nullptr, len + kPage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t r = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t a = (r + kPage - 1) & ~(std::uintptr_t{kPage} - 1);
  if (a > r) ::munmap(raw, a - r);                                              // the unaligned head
  if (r + len + kPage > a + len) ::munmap(reinterpret_cast<void*>(a + len), r + len + kPage - (a + len));  // and tail
  (void)::madvise(reinterpret_cast<void*>(a), len, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(a);
}
inline void unmap(void* p, std::size_t bytes) noexcept { ::munmap(p, (bytes + kPage - 1) & ~(kPage - 1)); }
inline constexpr bool kSupported = true;
#else
inline void* map(std::size_t) { throw std::bad_alloc(); }
inline void unmap(void*, std::size_t) noexcept {}
inline constexpr bool kSupported = false;
#endif
// Heap memory below 1 MB (kFrom), a mapping of map() above.
inline void* allocate(std::size_t bytes, std::size_t alignment) {
  if (kSupported && bytes >= kFrom) return map(bytes);  // 2 MB-aligned
  return ::operator new(bytes, std::align_val_t{alignment});
}
inline void deallocate(void* p, std::size_t bytes, std::size_t alignment) noexcept {
  if (kSupported && bytes >= kFrom) return unmap(p, bytes);
  ::operator delete(p, bytes, std::align_val_t{alignment});
}
}  // namespace huge_pages

// The heap below 1 MB; above, the mapping of huge_pages::map. Stateless, so vectors of it move and
// swap like std::vector.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(huge_pages::allocate(n * sizeof(T), alignof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { huge_pages::deallocate(p, n * sizeof(T), alignof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

// The same for a std::pmr arena (the apply stage's memo, verifier/chain/ApplyStage.hpp): its big
// chunks in huge pages.
class HugePageResource : public std::pmr::memory_resource {
  void* do_allocate(std::size_t bytes, std::size_t alignment) override { return huge_pages::allocate(bytes, alignment); }
  void do_deallocate(void* p, std::size_t bytes, std::size_t alignment) override { huge_pages::deallocate(p, bytes, alignment); }
  bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override { return this == &other; }
};

// The chain's big arrays.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace mrsc
