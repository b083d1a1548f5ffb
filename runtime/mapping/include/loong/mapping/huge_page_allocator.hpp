// Allocator for the map's and the planner's large buffers (tens of MB of voxel slots, bitsets,
// the A* hash table): 2 MB aligned and marked MADV_HUGEPAGE before the first touch, so that Linux
// backs them with transparent huge pages where it can. A front-end cycle touches these buffers
// sparsely (a crop reads the point slots of scattered occupied voxels, A* probes hash slots), and
// with 4 KB pages most of those touches missed the TLB. A hint only: without THP the buffers are
// ordinary pages.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace loong::mapping {

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    // At least one huge page: aligned_alloc needs a non-zero multiple of the alignment.
    const std::size_t bytes =
        std::max<std::size_t>(1, (n * sizeof(T) + kHugePage - 1) / kHugePage) * kHugePage;
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, bytes, MADV_HUGEPAGE);  // advice: failure leaves ordinary pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace loong::mapping
