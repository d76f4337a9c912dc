// Large buffers that are filled once (decoded images, FLIP's inputs and error
// maps): the first touch of fresh memory costs a page fault per 4 KB page, and
// on the shared (virtualised) machine that was measured at 550 ms for 64 MB,
// more than FLIP's filtering of a 1080p pair. Where the kernel offers
// transparent huge pages on request (Linux, "madvise" mode), the buffer asks
// for 2 MB pages: 17-25 ms for the same 64 MB. Elsewhere, nothing changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vkphong {

// v.reserve(n), the reserved bytes asked to be backed by huge pages before
// anything touches them. Call it on an empty vector, then assign or resize.
template <typename T>
void reserve_huge_pages(std::vector<T>& v, size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const uintptr_t begin = reinterpret_cast<uintptr_t>(v.data()), end = begin + n * sizeof(T);
  const uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice: failure is harmless
#endif
}

// A vector of n copies of `value` on huge pages where possible.
template <typename T>
std::vector<T> huge_page_vector(size_t n, const T& value = T()) {
  std::vector<T> v;
  reserve_huge_pages(v, n);
  v.assign(n, value);
  return v;
}

}  // namespace vkphong
