// A dense layer y = W x + b (optionally ReLU), packed for fast matrix-vector products in the
// time-allocation MLP's inference. The weights are stored in IEEE half precision and the products
// run in float32: 2 x 512 hidden units are ~2 MB of double weights per call, 1 MB as float and
// 0.5 MB as half. A front-end cycle finds them evicted from the caches, and a cold product is
// bound by that memory traffic (measured with the caches flushed: float 33-35 us, half 26-30 us;
// warm 11 against 6-8 us). Half rounding moves each weight by at most 2^-11 relative; the shipped
// network's durations move by ~2e-5 relative (tests), far below its error against the optimiser.
//
// Layout: rows in blocks of up to 64 (padded to a multiple of 8); inside a block, column j's
// entries are contiguous. A product walks each block once, column by column, keeping the block's
// partial sums in registers, and skips the columns whose input is exactly zero (after a ReLU,
// about half of them): skipping adds nothing that is not +0, so the result is unchanged.
// On x86-64 CPUs with AVX2, FMA and F16C (checked at run time) an intrinsics kernel converts the
// halves with vcvtph2ps, else portable loops convert in software (the project's baseline ISA is
// SSE2); both conversions are exact, so the two kernels differ only in the summation order.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace loong::trajectory {

// 64-byte aligned storage: a block column (up to 64 floats) spans whole cache lines.
template <typename T>
struct CacheAlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheAlignedAllocator() = default;
  template <typename U>
  CacheAlignedAllocator(const CacheAlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <typename U>
  bool operator==(const CacheAlignedAllocator<U>&) const {
    return true;
  }
};

using AlignedFloats = std::vector<float, CacheAlignedAllocator<float>>;
using AlignedHalves = std::vector<std::uint16_t, CacheAlignedAllocator<std::uint16_t>>;

// IEEE binary16 conversions: float_to_half rounds to nearest, ties to even, and saturates values
// beyond the half range, infinities included, at +-65504 (a weight never becomes infinite; NaN
// stays NaN); half_to_float is exact.
std::uint16_t float_to_half(float f);
float half_to_float(std::uint16_t h);

class PackedDenseLayer {
 public:
  static constexpr int kBlockRows = 64;

  // Packs W (rows x cols) as half (rounded from float) and b (rows) as float; allocates (call at
  // load time, not per cycle).
  void pack(const Eigen::MatrixXd& w, const Eigen::VectorXd& b);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  // Rows rounded up to a multiple of 8: the size `y` must have.
  int padded_rows() const { return padded_rows_; }

  // y = W x + b, then max(y, 0) when relu. x: cols() floats, y: padded_rows() floats (the padding
  // rows come out as 0). Allocation-free.
  void apply(const float* x, float* y, bool relu);

 private:
  int rows_ = 0, cols_ = 0, padded_rows_ = 0;
  AlignedHalves weights_;     // block after block, each cols x block height
  AlignedFloats bias_;        // padded_rows
  std::vector<int> nonzero_;  // indices of the non-zero inputs of the current product
};

}  // namespace loong::trajectory
