// An allocator for the big arrays that are filled once (the chain's transitions): past 1 MB they
// are mapped in 2 MB-aligned memory advised for huge pages, since first touches of 4 KB pages cost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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
}  // namespace huge_pages

// std::allocator below 1 MB; above, the mapping of huge_pages::map. Stateless, so vectors of it
// move and swap like std::vector.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (huge_pages::kSupported && n * sizeof(T) >= huge_pages::kFrom) return static_cast<T*>(huge_pages::map(n * sizeof(T)));
    return std::allocator<T>{}.allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (huge_pages::kSupported && n * sizeof(T) >= huge_pages::kFrom) return huge_pages::unmap(p, n * sizeof(T));
    std::allocator<T>{}.deallocate(p, n);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

// The chain's big arrays.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace mrsc
