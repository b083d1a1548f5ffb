// The time-allocation MLP: backpropagation against central finite differences of the loss,
// masking of padded segments, predict() (half weights, float32 sums) consistent with the training
// forward pass, Adam
// training that learns a known allocation (the trapezoid heuristic, an analytic target) on held-out
// data, and status codes on bad input.
#include "trajectory/time_allocation_mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "trajectory/heuristic_time_allocation.hpp"

namespace loong::trajectory {
namespace {

TEST(TimeAllocationMlp, BackpropMatchesFiniteDifferences) {
  TimeAllocationMlp net(2, 6, 11);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  const int b = 5;
  Eigen::MatrixXd x(net.num_inputs(), b), y(2, b), mask = Eigen::MatrixXd::Ones(2, b);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = n(rng);
  mask(1, 3) = 0.0;
  net.fit_normalisation(x);
  Eigen::VectorXd grad;
  net.loss(x, y, mask, &grad);
  const Eigen::VectorXd theta = net.parameters();
  ASSERT_EQ(grad.size(), theta.size());
  const double h = 1e-6;
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    Eigen::VectorXd t = theta;
    t[k] += h;
    net.set_parameters(t);
    const double lp = net.loss(x, y, mask);
    t[k] -= 2 * h;
    net.set_parameters(t);
    const double lm = net.loss(x, y, mask);
    EXPECT_NEAR(grad[k], (lp - lm) / (2 * h), 1e-6 * (1.0 + std::abs(grad[k]))) << "param " << k;
  }
  net.set_parameters(theta);
  // Masked entries do not influence the loss.
  Eigen::MatrixXd y2 = y;
  y2(1, 3) += 100.0;
  EXPECT_DOUBLE_EQ(net.loss(x, y, mask), net.loss(x, y2, mask));
}

TEST(TimeAllocationMlp, PredictIsTheTrainedForwardPass) {
  TimeAllocationMlp net(4, 512, 3);  // the DESIGN.md size
  Eigen::VectorXd x(net.num_inputs());
  Eigen::Matrix3Xd rel(3, 3);
  rel << 1, 2, 3, 0, 1, 0, 0, 0, 1;
  ASSERT_EQ(net.features(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), rel, x), Status::kOk);
  EXPECT_EQ(x.tail(3), Eigen::Vector3d::Zero());  // padding of the 4th waypoint
  Eigen::VectorXd d(3);
  ASSERT_EQ(net.predict(x, 3, d), Status::kOk);
  ASSERT_TRUE((d.array() > 0.0).all());
  // predict() runs in float32: each predicted log-duration equals the double forward pass of the
  // training loss up to float rounding (the loss with one unmasked output is its squared error).
  const auto squared_error = [&](const Eigen::VectorXd& durations, int i) {
    Eigen::MatrixXd targets = Eigen::MatrixXd::Zero(4, 1), mask = Eigen::MatrixXd::Zero(4, 1);
    targets(i, 0) = std::log(durations[i]);
    mask(i, 0) = 1.0;
    return net.loss(x, targets, mask);
  };
  // predict() stores the weights in half precision: against the unrounded network the
  // log-durations move by the half rounding of its weights (bounded here by 2e-3) ...
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::sqrt(squared_error(d, i)), 2e-3) << "output " << i;
  // ... and against the double forward pass of the half-rounded weights (biases stay float)
  // only by float rounding.
  const Eigen::VectorXd exact = net.parameters();
  Eigen::VectorXd rounded = exact;
  const Eigen::Index n_in = net.num_inputs(), h = net.hidden(), m = net.num_outputs();
  const Eigen::Index weight_blocks[3][2] = {
      {0, h * n_in}, {h * n_in + h, h * h}, {h * n_in + h + h * h + h, m * h}};
  for (const auto& [begin, size] : weight_blocks)
    for (Eigen::Index k = begin; k < begin + size; ++k)
      rounded[k] = half_to_float(float_to_half(static_cast<float>(exact[k])));
  EXPECT_GT((rounded - exact).cwiseAbs().maxCoeff(), 0.0);
  net.set_parameters(rounded);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::sqrt(squared_error(d, i)), 1e-5) << "output " << i;
  Eigen::VectorXd d_rounded(3);
  ASSERT_EQ(net.predict(x, 3, d_rounded), Status::kOk);
  EXPECT_EQ(d_rounded, d);  // rounding half-exact weights again changes nothing
  // The packed copy follows set_parameters: raising the output bias by 0.5 lengthens every
  // duration by exp(0.5).
  Eigen::VectorXd theta = net.parameters();
  theta.tail(4).array() += 0.5;
  net.set_parameters(theta);
  Eigen::VectorXd d2(3);
  ASSERT_EQ(net.predict(x, 3, d2), Status::kOk);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::log(d2[i]) - std::log(d[i]), 0.5, 1e-5);
    EXPECT_LT(std::sqrt(squared_error(d2, i)), 1e-5) << "output " << i;
  }
}

// Random problems with 1..M waypoints ahead; targets: log trapezoid durations, mask padding.
void make_dataset(int m, int n, unsigned seed, TimeAllocationMlp* net, Eigen::MatrixXd* x,
                  Eigen::MatrixXd* y, Eigen::MatrixXd* mask) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> count(1, m);
  x->setZero(net->num_inputs(), n);
  y->setZero(m, n);
  mask->setZero(m, n);
  for (int s = 0; s < n; ++s) {
    const int k = count(rng);
    Eigen::Matrix3Xd wp(3, k + 1);
    wp.col(0).setZero();
    for (int i = 1; i <= k; ++i) {
      wp.col(i) = wp.col(i - 1) + Eigen::Vector3d(2.5 + 1.5 * u(rng), 2.0 * u(rng), 0.5 * u(rng));
    }
    Eigen::VectorXd d(k);
    ASSERT_EQ(heuristic_durations(wp, {5.0, 8.0, 0.1}, d), Status::kOk);
    WaypointProblem p;
    p.waypoints = wp;
    ASSERT_EQ(net->training_sample(p, d, x->col(s), y->col(s), mask->col(s)), Status::kOk);
    // Layout: relative positions, zero padding, log targets, mask.
    // Heading frame: the first waypoint rotated about z onto +x.
    ASSERT_NEAR(x->col(s)[6], wp.col(1).head<2>().norm(), 1e-12);
    ASSERT_NEAR(x->col(s)[7], 0.0, 1e-12);
    ASSERT_EQ(x->col(s)[8], wp(2, 1));
    // Segment vectors: rotation keeps the second segment's length.
    if (k >= 2) {
      ASSERT_NEAR(x->col(s).segment<3>(9).norm(), (wp.col(2) - wp.col(1)).norm(), 1e-12);
    }
    ASSERT_NEAR(y->col(s)[0], std::log(d[0]), 1e-15);
    ASSERT_EQ(mask->col(s).sum(), k);
    if (k < m) {
      ASSERT_EQ(x->col(s).tail(3 * (m - k)).norm(), 0.0);
    }
  }
}

TEST(TimeAllocationMlp, AdamLearnsAKnownAllocation) {
  const int m = 2;
  TimeAllocationMlp net(m, 24, 9);
  Eigen::MatrixXd x, y, mask, xt, yt, maskt;
  make_dataset(m, 400, 1, &net, &x, &y, &mask);
  make_dataset(m, 200, 2, &net, &xt, &yt, &maskt);
  net.fit_normalisation(x);
  const double before = net.loss(xt, yt, maskt);
  AdamOptions opt;
  opt.learning_rate = 3e-3;
  opt.batch_size = 32;
  for (int epoch = 0; epoch < 200; ++epoch) net.train_epoch(x, y, mask, opt);
  const double after = net.loss(xt, yt, maskt);
  // Baseline: the best constant predictor, i.e. the variance of the held-out log-durations.
  const double mean = yt.cwiseProduct(maskt).sum() / maskt.sum();
  const double variance =
      (yt.array() - mean).matrix().cwiseProduct(maskt).squaredNorm() / maskt.sum();
  std::printf("MLP held-out loss: initial %.5f, trained %.5f, constant predictor %.5f\n", before,
              after, variance);
  EXPECT_LT(after, 0.1 * before);
  EXPECT_LT(after, 0.1 * variance);
  // RMS error of log T below 0.05 means durations within ~5 % on held-out problems.
  EXPECT_LT(std::sqrt(after), 0.05);
}

TEST(TimeAllocationMlp, RejectsBadInput) {
  TimeAllocationMlp net(2, 8);
  Eigen::VectorXd x(net.num_inputs()), d(2);
  Eigen::Matrix3Xd rel = Eigen::Matrix3Xd::Ones(3, 3);
  EXPECT_EQ(net.features(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), rel, x),
            Status::kTooManySegments);
  rel.resize(3, 2);
  rel.setOnes();
  rel(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(net.features(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), rel, x),
            Status::kNonFiniteInput);
  x.setZero();
  EXPECT_EQ(net.predict(x, 3, d), Status::kTooManySegments);
  EXPECT_EQ(net.predict(x, 1, d), Status::kOutOfRange);
  x[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(net.predict(x, 2, d), Status::kNonFiniteInput);
  EXPECT_THROW(TimeAllocationMlp(0, 8), std::invalid_argument);
  EXPECT_THROW(net.set_parameters(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace loong::trajectory
