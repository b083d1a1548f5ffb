#include "trajectory/packed_dense_layer.hpp"

#include <algorithm>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define LOONG_DENSE_AVX2 1
#endif

namespace loong::trajectory {

namespace {

// Partial sums of one row block over the listed columns (portable; the compiler vectorises the
// row loop for the baseline ISA).
void block_portable(const float* block, int height, const int* cols, int count, const float* x,
                    float* acc) {
  std::fill(acc, acc + height, 0.0f);
  for (int k = 0; k < count; ++k) {
    const int j = cols[k];
    const float xj = x[j];
    const float* w = block + static_cast<std::size_t>(j) * height;
    for (int r = 0; r < height; ++r) acc[r] += w[r] * xj;
  }
}

#ifdef LOONG_DENSE_AVX2
constexpr int kPrefetchAhead = 8;

// NV = height / 8 accumulators stay in registers; with NV = 8 the eight independent FMA chains
// cover the FMA latency at two FMAs per cycle.
template <int NV>
__attribute__((target("avx2,fma"))) void block_avx2(const float* block, const int* cols, int count,
                                                    const float* x, float* acc) {
  __m256 s[NV];
  for (int v = 0; v < NV; ++v) s[v] = _mm256_setzero_ps();
  for (int k = 0; k < count; ++k) {
    const int j = cols[k];
    const __m256 xj = _mm256_set1_ps(x[j]);
    const float* w = block + static_cast<std::size_t>(j) * (8 * NV);
    // The weights are cold in cache each cycle (the map and corridors evict them), and skipped
    // columns and 4 KiB page ends stop the hardware prefetcher: ask kPrefetchAhead columns ahead.
    if (k + kPrefetchAhead < count) {
      const char* ahead = reinterpret_cast<const char*>(
          block + static_cast<std::size_t>(cols[k + kPrefetchAhead]) * (8 * NV));
      for (int line = 0; line < NV * 32; line += 64) _mm_prefetch(ahead + line, _MM_HINT_T0);
    }
    for (int v = 0; v < NV; ++v) s[v] = _mm256_fmadd_ps(_mm256_load_ps(w + 8 * v), xj, s[v]);
  }
  for (int v = 0; v < NV; ++v) _mm256_store_ps(acc + 8 * v, s[v]);
}

__attribute__((target("avx2,fma"))) void block_avx2_any(const float* block, int height,
                                                        const int* cols, int count, const float* x,
                                                        float* acc) {
  switch (height / 8) {
    case 1:
      return block_avx2<1>(block, cols, count, x, acc);
    case 2:
      return block_avx2<2>(block, cols, count, x, acc);
    case 3:
      return block_avx2<3>(block, cols, count, x, acc);
    case 4:
      return block_avx2<4>(block, cols, count, x, acc);
    case 5:
      return block_avx2<5>(block, cols, count, x, acc);
    case 6:
      return block_avx2<6>(block, cols, count, x, acc);
    case 7:
      return block_avx2<7>(block, cols, count, x, acc);
    default:
      return block_avx2<8>(block, cols, count, x, acc);
  }
}

const bool kHaveAvx2Fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif

}  // namespace

void PackedDenseLayer::pack(const Eigen::MatrixXd& w, const Eigen::VectorXd& b) {
  rows_ = static_cast<int>(w.rows());
  cols_ = static_cast<int>(w.cols());
  padded_rows_ = (rows_ + 7) / 8 * 8;
  weights_.assign(static_cast<std::size_t>(padded_rows_) * cols_, 0.0f);
  bias_.assign(static_cast<std::size_t>(padded_rows_), 0.0f);
  nonzero_.assign(static_cast<std::size_t>(cols_), 0);
  float* out = weights_.data();
  for (int r0 = 0; r0 < padded_rows_; r0 += kBlockRows) {
    const int height = std::min(kBlockRows, padded_rows_ - r0);
    for (int j = 0; j < cols_; ++j) {
      for (int r = 0; r < height; ++r) {
        out[r] = r0 + r < rows_ ? static_cast<float>(w(r0 + r, j)) : 0.0f;
      }
      out += height;
    }
  }
  for (int r = 0; r < rows_; ++r) bias_[static_cast<std::size_t>(r)] = static_cast<float>(b[r]);
}

void PackedDenseLayer::apply(const float* x, float* y, bool relu) {
  int count = 0;
  for (int j = 0; j < cols_; ++j) {
    if (x[j] != 0.0f) nonzero_[static_cast<std::size_t>(count++)] = j;
  }
  const float* block = weights_.data();
  for (int r0 = 0; r0 < padded_rows_; r0 += kBlockRows) {
    const int height = std::min(kBlockRows, padded_rows_ - r0);
    alignas(64) float acc[kBlockRows];
#ifdef LOONG_DENSE_AVX2
    if (kHaveAvx2Fma) {
      block_avx2_any(block, height, nonzero_.data(), count, x, acc);
    } else {
      block_portable(block, height, nonzero_.data(), count, x, acc);
    }
#else
    block_portable(block, height, nonzero_.data(), count, x, acc);
#endif
    for (int r = 0; r < height; ++r) {
      const float v = acc[r] + bias_[static_cast<std::size_t>(r0 + r)];
      y[r0 + r] = relu ? std::max(v, 0.0f) : v;
    }
    block += static_cast<std::size_t>(height) * cols_;
  }
}

}  // namespace loong::trajectory
