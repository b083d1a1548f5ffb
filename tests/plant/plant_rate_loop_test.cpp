// Rate-loop FCU model: tracking a body-rate step and holding hover on collective = g.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/plant.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

PlantConfig rateConfig(double motor_time_constant) {
  PlantConfig c;
  c.input_mode = InputMode::kBodyRate;
  c.rate_loop.inner_rate_hz = 500.0;
  c.motor_time_constant = motor_time_constant;
  return c;
}

PlantCommand rateCommand(const Eigen::Vector3d& rate, double collective) {
  PlantCommand c;
  c.body_rate = rate;
  c.collective = collective;
  return c;
}

struct StepMetrics {
  double overshoot = 0.0;      // max(w) / setpoint - 1
  double settling_time = 0.0;  // last time |w - setpoint| > 2 % of the setpoint
  double cross_axis = 0.0;     // max |w| on the other axes
};

StepMetrics rateStep(double motor_time_constant, int axis, double setpoint) {
  Plant plant(rateConfig(motor_time_constant));
  plant.reset(test::restState(test::hoverThrust()));
  Eigen::Vector3d sp = Eigen::Vector3d::Zero();
  sp[axis] = setpoint;
  StepMetrics m;
  double peak = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const PlantStep s = plant.step(rateCommand(sp, test::defaultParams().gravity));
    EXPECT_EQ(s.status, PlantStatus::kOk) << s.message;
    const Eigen::Vector3d w = s.true_state.segment<3>(10);
    peak = std::max(peak, w[axis] / setpoint);
    if (std::abs(w[axis] - setpoint) > 0.02 * std::abs(setpoint)) m.settling_time = s.time;
    for (int j = 0; j < 3; ++j) {
      if (j != axis) m.cross_axis = std::max(m.cross_axis, std::abs(w[j]));
    }
  }
  m.overshoot = peak - 1.0;
  return m;
}

TEST(PlantRateLoop, RollRateStepSettlesWithoutOvershootWhenRotorsAreInstant) {
  const StepMetrics m = rateStep(0.0, 0, 2.0);
  // Kp = 20 1/s: first order with a 50 ms time constant, so 2 % in ~0.2 s.
  EXPECT_LT(m.settling_time, 0.25);
  EXPECT_GT(m.settling_time, 0.1);  // not instantaneous: the loop has a finite bandwidth
  EXPECT_LT(m.overshoot, 0.02);
  EXPECT_LT(m.cross_axis, 1e-2);
}

TEST(PlantRateLoop, PitchRateStepWithMotorLagSettlesWithBoundedOvershoot) {
  const StepMetrics m = rateStep(0.02, 1, -2.0);
  EXPECT_LT(m.settling_time, 0.3);
  EXPECT_LT(m.overshoot, 0.08);
  EXPECT_LT(m.cross_axis, 1e-2);
}

TEST(PlantRateLoop, YawRateStepSettles) {
  const StepMetrics m = rateStep(0.0, 2, 0.3);
  EXPECT_LT(m.settling_time, 0.6);
  EXPECT_LT(m.overshoot, 0.05);
}

TEST(PlantRateLoop, HoldsHoverWithCollectiveEqualToGravity) {
  Plant plant(rateConfig(0.02));
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  plant.reset(x0);
  for (int k = 0; k < 200; ++k) {
    const PlantStep s =
        plant.step(rateCommand(Eigen::Vector3d::Zero(), test::defaultParams().gravity));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
  }
  EXPECT_LT((plant.state().head<3>() - x0.head<3>()).norm(), 1e-9);
  EXPECT_LT(plant.state().segment<3>(7).norm(), 1e-9);
  EXPECT_LT(plant.state().segment<3>(10).norm(), 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(plant.state()[13 + i], test::hoverThrust(), 1e-9);
}

}  // namespace
}  // namespace loong::plant
