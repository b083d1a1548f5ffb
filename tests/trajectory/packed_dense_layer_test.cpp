// The float32 packed dense layer against Eigen's double product: sizes with full and partial
// 64-row blocks and rows that are not a multiple of 8, inputs with exact zeros (skipped columns)
// and the ReLU, padding rows that stay zero.
#include "trajectory/packed_dense_layer.hpp"

#include <gtest/gtest.h>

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
      Eigen::VectorXd ref = w * x + b;
      if (relu) ref = ref.cwiseMax(0.0);
      // Rounding bound of a float dot product of `cols` terms plus the rounding of w to float:
      // (cols + 2) unit roundoffs of the sum of |terms| (Higham, Accuracy and Stability, 3.1).
      const Eigen::VectorXd scale = w.cwiseAbs() * x.cwiseAbs() + b.cwiseAbs();
      for (int i = 0; i < rows; ++i) {
        EXPECT_NEAR(y[static_cast<std::size_t>(i)], ref[i], (cols + 2) * 0x1p-24 * scale[i])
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

}  // namespace
}  // namespace loong::trajectory
