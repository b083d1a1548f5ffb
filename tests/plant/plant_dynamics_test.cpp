// Closed-form rigid-body motion: free fall with linear drag, torque-free rotation about a
// principal axis, and the hover equilibrium.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "plant/plant.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

using test::defaultParams;

TEST(PlantDynamics, FreeFallWithDragMatchesClosedForm) {
  const auto params = defaultParams();
  Plant plant(test::closedFormConfig());
  Eigen::VectorXd x = test::restState(0.0);
  const Eigen::Vector3d p0(0.1, -0.2, 0.5), v0(0.5, -0.3, 0.4);
  x.segment<3>(0) = p0;
  x.segment<3>(7) = v0;
  plant.reset(x);
  const double g = params.gravity;
  const Eigen::Vector3d d = params.drag;
  for (int k = 1; k <= 100; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(0.0));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
    const double t = k * plant.tick();
    // Level attitude: R D R^T = D, so each axis is v' = -d v (- g on z).
    for (int i = 0; i < 3; ++i) {
      const double vinf = i == 2 ? -g / d[i] : 0.0;
      const double e = std::exp(-d[i] * t);
      const double v = vinf + (v0[i] - vinf) * e;
      const double p = p0[i] + vinf * t + (v0[i] - vinf) * (1.0 - e) / d[i];
      EXPECT_NEAR(s.true_state[7 + i], v, 1e-9) << "axis " << i << " t " << t;
      EXPECT_NEAR(s.true_state[i], p, 1e-9) << "axis " << i << " t " << t;
    }
    EXPECT_NEAR(s.time, t, 1e-12);
  }
}

TEST(PlantDynamics, TorqueFreePrincipalAxisRotationMatchesClosedFormQuaternion) {
  Plant plant(PlantConfig{});
  Eigen::VectorXd x = test::restState(0.0);
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()));
  x.segment<4>(3) << q0.w(), q0.x(), q0.y(), q0.z();
  const double rate = 2.5;  // rad/s about body x, a principal axis: w x J w = 0
  x[10] = rate;
  plant.reset(x);
  for (int k = 1; k <= 100; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(0.0));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
    const double t = k * plant.tick();
    // q(t) = q0 ⊗ [cos(wt/2), sin(wt/2) e_x]
    const Eigen::Quaterniond q =
        q0 * Eigen::Quaterniond(Eigen::AngleAxisd(rate * t, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(s.true_state[3], q.w(), 1e-9) << t;
    EXPECT_NEAR(s.true_state[4], q.x(), 1e-9) << t;
    EXPECT_NEAR(s.true_state[5], q.y(), 1e-9) << t;
    EXPECT_NEAR(s.true_state[6], q.z(), 1e-9) << t;
    EXPECT_NEAR(s.true_state[10], rate, 1e-9);
    EXPECT_NEAR(s.true_state[11], 0.0, 1e-9);
    EXPECT_NEAR(s.true_state[12], 0.0, 1e-9);
  }
}

TEST(PlantDynamics, HoverEquilibriumHoldsForTenSeconds) {
  Plant plant(PlantConfig{});
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  plant.reset(x0);
  double max_drift = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(test::hoverThrust()));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
    max_drift = std::max(max_drift, (s.true_state - x0).cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(plant.time(), 10.0, 1e-9);
  EXPECT_LT(max_drift, 1e-9);
  // A 1 % thrust excess must lift off measurably: the equilibrium is not a frozen plant.
  plant.reset(x0);
  for (int k = 0; k < 100; ++k) plant.step(test::thrustCommand(1.01 * test::hoverThrust()));
  EXPECT_GT(plant.state()[2], 0.01);
}

}  // namespace
}  // namespace loong::plant
