// The packed dense layer (half weights, float32 sums) against Eigen's double product: sizes with
// full and partial 64-row blocks and rows that are not a multiple of 8, inputs with exact zeros
// (skipped columns) and the ReLU, padding rows that stay zero; the half conversions against
// hand-worked encodings (ties to even, subnormals, saturation) and a round trip of every half.
#include "trajectory/packed_dense_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace loong::trajectory {
namespace {

TEST(PackedDenseLayer, MatchesTheDoubleProductUpToFloatRounding) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::bernoulli_distribution zero(0.4);
  for (const auto& [rows, cols] :
       {std::pair{1, 1}, {12, 512}, {13, 42}, {64, 7}, {70, 33}, {512, 42}, {512, 512}, {130, 5}}) {
    Eigen::MatrixXd w(rows, cols);
    Eigen::VectorXd b(rows), x(cols);
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = n(rng);
    for (int i = 0; i < rows; ++i) b[i] = n(rng);
    for (int j = 0; j < cols; ++j) x[j] = zero(rng) ? 0.0 : n(rng);
    // Exactly representable inputs, so the only difference is the float arithmetic.
    x = x.cast<float>().cast<double>();
    PackedDenseLayer layer;
    layer.pack(w, b);
    ASSERT_EQ(layer.rows(), rows);
    ASSERT_EQ(layer.cols(), cols);
    ASSERT_EQ(layer.padded_rows() % 8, 0);
    ASSERT_GE(layer.padded_rows(), rows);
    ASSERT_LT(layer.padded_rows(), rows + 8);
    std::vector<float> xf(x.data(), x.data() + cols);
    for (const bool relu : {false, true}) {
      std::vector<float> y(static_cast<std::size_t>(layer.padded_rows()), -7.0f);
      layer.apply(xf.data(), y.data(), relu);
      // The stored weights: w rounded to float, then to half.
      Eigen::MatrixXd wh(rows, cols);
      for (Eigen::Index i = 0; i < w.size(); ++i)
        wh.data()[i] = half_to_float(float_to_half(static_cast<float>(w.data()[i])));
      Eigen::VectorXd ref = wh * x + b, ref_exact = w * x + b;
      if (relu) {
        ref = ref.cwiseMax(0.0);
        ref_exact = ref_exact.cwiseMax(0.0);
      }
      // Rounding bound of a float dot product of `cols` terms plus the rounding of b to float:
      // (cols + 2) unit roundoffs of the sum of |terms| (Higham, Accuracy and Stability, 3.1).
      const Eigen::VectorXd scale = wh.cwiseAbs() * x.cwiseAbs() + b.cwiseAbs();
      // Against the unrounded w, each weight also moved by at most 2^-11 relative (and 2^-25
      // absolute in the subnormal range).
      const Eigen::VectorXd half_err =
          0x1p-11 * (w.cwiseAbs() * x.cwiseAbs()) +
          Eigen::VectorXd::Constant(rows, 0x1p-25 * x.cwiseAbs().sum());
      for (int i = 0; i < rows; ++i) {
        const float yi = y[static_cast<std::size_t>(i)];
        EXPECT_NEAR(yi, ref[i], (cols + 2) * 0x1p-24 * scale[i])
            << rows << "x" << cols << " row " << i << " relu " << relu;
        EXPECT_NEAR(yi, ref_exact[i], (cols + 2) * 0x1p-24 * scale[i] + half_err[i])
            << rows << "x" << cols << " row " << i << " relu " << relu;
      }
      for (int i = rows; i < layer.padded_rows(); ++i) {
        EXPECT_EQ(y[static_cast<std::size_t>(i)], 0.0f) << "padding row " << i;
      }
    }
  }
}

TEST(PackedDenseLayer, AllZeroInputGivesTheBias) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Constant(20, 9, 3.0);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(20, -1.0, 1.0);
  PackedDenseLayer layer;
  layer.pack(w, b);
  const std::vector<float> x(9, 0.0f);
  std::vector<float> y(static_cast<std::size_t>(layer.padded_rows()));
  layer.apply(x.data(), y.data(), true);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(y[static_cast<std::size_t>(i)], std::max(static_cast<float>(b[i]), 0.0f));
  }
}

TEST(PackedDenseLayer, HalfConversionsRoundToNearestEvenAndSaturate) {
  EXPECT_EQ(float_to_half(1.0f), 0x3c00);
  EXPECT_EQ(float_to_half(-2.0f), 0xc000);
  EXPECT_EQ(float_to_half(0.0f), 0x0000);
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  // 1 + 2^-11 lies half-way between 1 and 1 + 2^-10: ties to the even mantissa (1); 1 + 3 * 2^-11
  // lies half-way between 1 + 2^-10 and 1 + 2^-9: ties to 1 + 2^-9 (mantissa 2).
  EXPECT_EQ(float_to_half(1.0f + 0x1p-11f), 0x3c00);
  EXPECT_EQ(float_to_half(1.0f + 3 * 0x1p-11f), 0x3c02);
  EXPECT_EQ(float_to_half(1.0f + 0x1p-11f + 0x1p-20f), 0x3c01);  // above half-way: up
  // Mantissa carry into the exponent: just below 2, rounded up, is 2.
  EXPECT_EQ(float_to_half(2.0f - 0x1p-12f), 0x4000);
  // Subnormals m * 2^-24: 2^-24 is m = 1; 2^-25 ties to even (0); 3 * 2^-25 ties to m = 2.
  EXPECT_EQ(float_to_half(0x1p-24f), 0x0001);
  EXPECT_EQ(float_to_half(0x1p-25f), 0x0000);
  EXPECT_EQ(float_to_half(3 * 0x1p-25f), 0x0002);
  EXPECT_EQ(float_to_half(0x1p-14f - 0x1p-26f), 0x0400);  // rounds up to the smallest normal
  // Largest finite half 65504; beyond it (and infinity) saturates.
  EXPECT_EQ(float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(float_to_half(65519.0f), 0x7bff);
  EXPECT_EQ(float_to_half(1e9f), 0x7bff);
  EXPECT_EQ(float_to_half(-std::numeric_limits<float>::infinity()), 0xfbff);
  EXPECT_TRUE(std::isnan(half_to_float(float_to_half(std::nanf("")))));
  EXPECT_EQ(half_to_float(0x3555), 0x1.554p-2f);
  EXPECT_EQ(half_to_float(0x0001), 0x1p-24f);
  EXPECT_EQ(half_to_float(0x7c00), std::numeric_limits<float>::infinity());
  // Every finite half converts to float and back unchanged.
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    if ((h & 0x7c00) == 0x7c00) continue;  // Inf / NaN
    const auto half = static_cast<std::uint16_t>(h);
    ASSERT_EQ(float_to_half(half_to_float(half)), half) << std::hex << h;
  }
}

}  // namespace
}  // namespace loong::trajectory
