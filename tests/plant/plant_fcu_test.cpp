// The simulated plant behind the FCU seam (plant_fcu.hpp): the same flight as Plant::step to the
// bit for either kind, rejections that leave the plant untouched, the FCU state it reports, and
// its clock.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "plant/plant_fcu.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

fcu::RotorThrustSetpoint rotor_setpoint(const Eigen::Vector4d& f) {
  fcu::RotorThrustSetpoint sp;
  sp.count = 4;
  for (int i = 0; i < 4; ++i) sp.thrust[static_cast<std::size_t>(i)] = f[i];
  return sp;
}

TEST(PlantFcu, RotorThrustSetpointsFlyExactlyLikePlantStep) {
  PlantConfig c;  // kRotorThrust
  Plant oracle(c);
  PlantFcu fcu(fcu::SetpointKind::kRotorThrust, c);
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  oracle.reset(x0);
  fcu.reset(x0);
  for (int k = 0; k < 50; ++k) {
    // Uneven thrusts (one above the limit, one below zero): the plant's clamps act alike.
    const Eigen::Vector4d f(4.0 + 0.02 * k, 3.5, 13.5, -1.0 + 0.1 * k);
    PlantCommand cmd;
    cmd.rotor_thrusts = f;
    const PlantStep want = oracle.step(cmd);
    ASSERT_EQ(fcu.send(rotor_setpoint(f), sim_time_point(k * 0.01)),
              fcu::SetpointStatus::kAccepted);
    fcu.update(sim_time_point((k + 1) * 0.01));
    ASSERT_EQ(fcu.last_step().status, PlantStatus::kOk);
    ASSERT_EQ(fcu.last_step().true_state, want.true_state) << "tick " << k;
  }
  EXPECT_EQ(fcu.counters().setpoints_accepted, 50u);
}

TEST(PlantFcu, BodyRateSetpointsFlyTheRateLoopWithCollectiveInNewtons) {
  PlantConfig c;
  c.input_mode = InputMode::kBodyRate;
  Plant oracle(c);
  c.input_mode = InputMode::kRotorThrust;  // replaced by the kind's mode
  PlantFcu fcu(fcu::SetpointKind::kBodyRate, c);
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  oracle.reset(x0);
  fcu.reset(x0);
  const double m = test::defaultParams().mass;
  for (int k = 0; k < 30; ++k) {
    PlantCommand cmd;
    cmd.body_rate = Eigen::Vector3d(1.0, -0.5, 0.2);
    cmd.collective = 12.0;  // m/s^2
    const PlantStep want = oracle.step(cmd);
    fcu::BodyRateSetpoint sp;
    sp.rate = {1.0, -0.5, 0.2};
    sp.collective = m * 12.0;  // N
    ASSERT_EQ(fcu.send(sp, sim_time_point(k * 0.01)), fcu::SetpointStatus::kAccepted);
    fcu.update(sim_time_point((k + 1) * 0.01));
    // m * 12 / m may differ from 12 in the last bit: agreement to round-off.
    ASSERT_LT((fcu.last_step().true_state - want.true_state).lpNorm<Eigen::Infinity>(), 1e-9);
  }
  // The reported gyro is the true body rate (the rate loop has reached most of the roll rate).
  EXPECT_DOUBLE_EQ(fcu.state().body_rate[0], fcu.last_step().true_state[10]);
  EXPECT_GT(fcu.state().body_rate[0], 0.9);
}

TEST(PlantFcu, RejectedSetpointsLeaveThePlantAlone) {
  PlantFcu rotors(fcu::SetpointKind::kRotorThrust, PlantConfig{});
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  rotors.reset(x0);
  fcu::BodyRateSetpoint rates;
  EXPECT_EQ(rotors.send(rates, {}), fcu::SetpointStatus::kRejectedUnsupported);
  fcu::RotorThrustSetpoint nan = rotor_setpoint(Eigen::Vector4d::Constant(3.8));
  nan.thrust[2] = std::nan("");
  EXPECT_EQ(rotors.send(nan, {}), fcu::SetpointStatus::kRejectedNonFinite);
  fcu::RotorThrustSetpoint six = rotor_setpoint(Eigen::Vector4d::Constant(3.8));
  six.count = 6;
  EXPECT_EQ(rotors.send(six, {}), fcu::SetpointStatus::kRejectedShape);
  EXPECT_EQ(rotors.counters().setpoints_rejected, 3u);
  EXPECT_EQ(rotors.command().rotor_thrusts, x0.segment(13, 4));  // the hold command stays
  rotors.request_disarm({});
  EXPECT_EQ(rotors.send(rotor_setpoint(Eigen::Vector4d::Constant(3.8)), {}),
            fcu::SetpointStatus::kRejectedNotArmed);

  PlantFcu rate_loop(fcu::SetpointKind::kBodyRate, PlantConfig{});
  rate_loop.reset(x0);
  EXPECT_EQ(rate_loop.send(rotor_setpoint(Eigen::Vector4d::Constant(3.8)), {}),
            fcu::SetpointStatus::kRejectedUnsupported);
  rates.rate[1] = INFINITY;
  EXPECT_EQ(rate_loop.send(rates, {}), fcu::SetpointStatus::kRejectedNonFinite);
  EXPECT_EQ(rate_loop.plant().time(), 0.0);
}

TEST(PlantFcu, UpdateRunsEveryWholeTickUpToNowAndReportsTheAttitude) {
  PlantFcu fcu(fcu::SetpointKind::kRotorThrust, PlantConfig{});
  Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  // Yaw 30 deg, then roll 10 deg (Z-Y-X): the FCU reports exactly those Euler angles.
  const double yaw = 30.0 * std::numbers::pi / 180.0, roll = 10.0 * std::numbers::pi / 180.0;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  x0.segment<4>(3) << q.w(), q.x(), q.y(), q.z();
  fcu.reset(x0);
  EXPECT_NEAR(fcu.state().attitude[0], roll, 1e-12);
  EXPECT_NEAR(fcu.state().attitude[1], 0.0, 1e-12);
  EXPECT_NEAR(fcu.state().attitude[2], yaw, 1e-12);
  EXPECT_EQ(fcu.state().phase, fcu::LinkPhase::kArmed);
  fcu.update(sim_time_point(0.0549));  // 5 whole ticks fit before 54.9 ms
  EXPECT_NEAR(fcu.plant().time(), 0.05, 1e-12);
  fcu.update(sim_time_point(0.0549));  // nothing more
  EXPECT_NEAR(fcu.plant().time(), 0.05, 1e-12);
  EXPECT_EQ(fcu.counters().frames_sent, 5u);
}

}  // namespace
}  // namespace loong::plant
