#include "trajectory/packed_dense_layer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <cpuid.h>
#include <immintrin.h>
#define LOONG_DENSE_AVX2 1
#endif

namespace loong::trajectory {

std::uint16_t float_to_half(float f) {
  const std::uint32_t x = std::bit_cast<std::uint32_t>(f);
  const auto sign = static_cast<std::uint16_t>((x >> 16) & 0x8000u);
  const std::uint32_t mag = x & 0x7fffffffu;
  if (mag > 0x7f800000u) return static_cast<std::uint16_t>(sign | 0x7e00u);  // NaN
  // From half-way between 65504 and 65536 up (infinity included): the largest finite half.
  if (mag >= 0x477ff000u) return static_cast<std::uint16_t>(sign | 0x7bffu);
  if (mag < 0x38800000u) {
    // Below 2^-14: a half subnormal m * 2^-24. Scaling by 2^24 is exact, and nearbyint rounds to
    // nearest even in the default mode; m = 1024 is the smallest normal, encoded the same way.
    const float m = std::nearbyint(std::bit_cast<float>(mag) * 0x1p24f);
    return static_cast<std::uint16_t>(sign | static_cast<std::uint16_t>(m));
  }
  // Normal: rebias the exponent, keep the top 10 mantissa bits, round the 13 dropped ones to
  // nearest even (a carry into the exponent gives the next binade, as it should).
  std::uint32_t h = (((mag >> 23) - 127u + 15u) << 10) | ((mag >> 13) & 0x3ffu);
  const std::uint32_t rest = mag & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (h & 1u) != 0)) ++h;
  return static_cast<std::uint16_t>(sign | h);
}

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t e = (h >> 10) & 0x1fu, m = h & 0x3ffu;
  if (e == 0) {  // zero or subnormal: m * 2^-24, exact in float
    const float v = static_cast<float>(m) * 0x1p-24f;
    return sign != 0 ? -v : v;
  }
  if (e == 31) return std::bit_cast<float>(sign | 0x7f800000u | (m << 13));  // Inf / NaN
  return std::bit_cast<float>(sign | ((e - 15u + 127u) << 23) | (m << 13));
}

namespace {

// Partial sums of one row block over the listed columns (portable; the compiler vectorises the
// row loop for the baseline ISA).
void block_portable(const std::uint16_t* block, int height, const int* cols, int count,
                    const float* x, float* acc) {
  std::fill(acc, acc + height, 0.0f);
  for (int k = 0; k < count; ++k) {
    const int j = cols[k];
    const float xj = x[j];
    const std::uint16_t* w = block + static_cast<std::size_t>(j) * height;
    for (int r = 0; r < height; ++r) acc[r] += half_to_float(w[r]) * xj;
  }
}

#ifdef LOONG_DENSE_AVX2
constexpr int kPrefetchAhead = 8;

// NV = height / 8 accumulators stay in registers; with NV = 8 the eight independent FMA chains
// cover the FMA latency at two FMAs per cycle.
template <int NV>
__attribute__((target("avx2,fma,f16c"))) void block_avx2(const std::uint16_t* block,
                                                         const int* cols, int count, const float* x,
                                                         float* acc) {
  __m256 s[NV];
  for (int v = 0; v < NV; ++v) s[v] = _mm256_setzero_ps();
  for (int k = 0; k < count; ++k) {
    const int j = cols[k];
    const __m256 xj = _mm256_set1_ps(x[j]);
    const std::uint16_t* w = block + static_cast<std::size_t>(j) * (8 * NV);
    // The weights are cold in cache each cycle (the map and corridors evict them), and skipped
    // columns and 4 KiB page ends stop the hardware prefetcher: ask kPrefetchAhead columns ahead.
    if (k + kPrefetchAhead < count) {
      const char* ahead = reinterpret_cast<const char*>(
          block + static_cast<std::size_t>(cols[k + kPrefetchAhead]) * (8 * NV));
      for (int line = 0; line < NV * 16; line += 64) _mm_prefetch(ahead + line, _MM_HINT_T0);
    }
    for (int v = 0; v < NV; ++v) {
      const __m256 wv =
          _mm256_cvtph_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(w + 8 * v)));
      s[v] = _mm256_fmadd_ps(wv, xj, s[v]);
    }
  }
  for (int v = 0; v < NV; ++v) _mm256_store_ps(acc + 8 * v, s[v]);
}

__attribute__((target("avx2,fma,f16c"))) void block_avx2_any(const std::uint16_t* block, int height,
                                                             const int* cols, int count,
                                                             const float* x, float* acc) {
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

// F16C from CPUID leaf 1 (clang 14's __builtin_cpu_supports does not know "f16c"); AVX2's check
// already covers the OS saving the ymm registers.
bool cpu_has_f16c() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(1, &a, &b, &c, &d) != 0 && (c & bit_F16C) != 0;
}

const bool kHaveAvx2Fma =
    __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && cpu_has_f16c();
#endif

}  // namespace

void PackedDenseLayer::pack(const Eigen::MatrixXd& w, const Eigen::VectorXd& b) {
  rows_ = static_cast<int>(w.rows());
  cols_ = static_cast<int>(w.cols());
  padded_rows_ = (rows_ + 7) / 8 * 8;
  weights_.assign(static_cast<std::size_t>(padded_rows_) * cols_, 0);
  bias_.assign(static_cast<std::size_t>(padded_rows_), 0.0f);
  nonzero_.assign(static_cast<std::size_t>(cols_), 0);
  std::uint16_t* out = weights_.data();
  for (int r0 = 0; r0 < padded_rows_; r0 += kBlockRows) {
    const int height = std::min(kBlockRows, padded_rows_ - r0);
    for (int j = 0; j < cols_; ++j) {
      for (int r = 0; r < height; ++r) {
        out[r] = r0 + r < rows_ ? float_to_half(static_cast<float>(w(r0 + r, j))) : 0;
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
  const std::uint16_t* block = weights_.data();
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
