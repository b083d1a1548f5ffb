// Mixer: exact allocation when feasible; limits and roll/pitch > collective > yaw priority.
#include <gtest/gtest.h>

#include "plant/mixer.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

Eigen::Vector4d delivered(const Mixer& m, const Eigen::VectorXd& f) {
  return m.allocation() * f;
}

TEST(Mixer, FeasibleRequestIsAllocatedExactly) {
  const auto params = test::defaultParams();
  const Mixer mixer(params);
  const Eigen::Vector3d tau(0.3, -0.2, 0.05);
  const MixerOutput out = mixer.mix(15.0, tau);
  const Eigen::Vector4d w = delivered(mixer, out.thrusts);
  EXPECT_NEAR(w[0], 15.0, 1e-12);
  EXPECT_NEAR((w.tail<3>() - tau).norm(), 0.0, 1e-12);
  EXPECT_EQ(out.roll_pitch_scale, 1.0);
  EXPECT_EQ(out.yaw_scale, 1.0);
  // Torque-free request: equal rotor thrusts.
  const MixerOutput hover = mixer.mix(4.0 * 3.0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(hover.thrusts[i], 3.0, 1e-12);
}

TEST(Mixer, YawIsSacrificedBeforeRollAndPitch) {
  const auto params = test::defaultParams();
  const double f_max = params.rotors[0].thrust_max;
  const Mixer mixer(params);
  // Roll torque that needs most of the range, plus a yaw torque that cannot also fit.
  const double a = 0.1125 / std::sqrt(2.0);
  const double tau_x = 0.8 * f_max * 2.0 * a;  // rotor spread 0.8 f_max
  const Eigen::Vector3d tau(tau_x, 0.0, 0.2);
  const MixerOutput out = mixer.mix(2.0 * f_max, tau);
  const Eigen::Vector4d w = delivered(mixer, out.thrusts);
  EXPECT_EQ(out.roll_pitch_scale, 1.0);
  EXPECT_NEAR(w[1], tau_x, 1e-9);
  EXPECT_LT(out.yaw_scale, 1.0);
  EXPECT_GT(out.yaw_scale, 0.0);
  EXPECT_NEAR(w[3], out.yaw_scale * tau.z(), 1e-9);
  EXPECT_NEAR(w[0], out.collective, 1e-9);
  EXPECT_GE(out.thrusts.minCoeff(), 0.0);
  EXPECT_LE(out.thrusts.maxCoeff(), f_max);
  // The yaw share is the largest that fits: a touch more pushes a rotor out of range.
  const double more = std::min(1.0, out.yaw_scale + 1e-6);
  const Eigen::VectorXd push =
      mixer.allocation().completeOrthogonalDecomposition().pseudoInverse() *
      Eigen::Vector4d(out.collective, tau_x, 0.0, more * tau.z());
  EXPECT_TRUE(push.maxCoeff() > f_max || push.minCoeff() < 0.0);
}

TEST(Mixer, ImpossibleRollIsScaledAndCollectiveClampedIntoLimits) {
  const auto params = test::defaultParams();
  const double f_max = params.rotors[0].thrust_max;
  const Mixer mixer(params);
  const Eigen::Vector3d tau(100.0, 50.0, 1.0);
  const MixerOutput out = mixer.mix(100.0 * f_max, tau);
  EXPECT_LT(out.roll_pitch_scale, 1.0);
  EXPECT_GE(out.thrusts.minCoeff(), 0.0);
  EXPECT_LE(out.thrusts.maxCoeff(), f_max);
  const Eigen::Vector4d w = delivered(mixer, out.thrusts);
  // Direction of the roll/pitch torque is kept.
  EXPECT_NEAR(w[1] / w[2], 2.0, 1e-6);
}

TEST(Mixer, RejectsNonFiniteRequests) {
  const Mixer mixer(test::defaultParams());
  EXPECT_THROW(mixer.mix(std::nan(""), Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace loong::plant
