// From the MPCC plan to the FCU's setpoint (setpoint_shaper.hpp). The body-rate shaper is judged
// by the rate-loop FCU model of the plant (PID + mixer, integrated by CVODE), not by its own
// formula: flown through it, the vehicle's body rate must follow the plan's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/plant_fcu.hpp"
#include "scenario/setpoint_shaper.hpp"

namespace loong::scenario {
namespace {

const models::QuadrotorParams kParams = models::QuadrotorParams::paper_default();

// The fields of the solver interface a shaper reads (the default airframe's layout).
loong_solver_interface layout() {
  loong_solver_interface I{};
  I.nx = 19;
  I.n_rotors = 4;
  I.idx_p = 0;
  I.idx_q = 3;
  I.idx_v = 7;
  I.idx_w = 10;
  I.idx_f = 13;
  I.idx_theta = 17;
  I.idx_vtheta = 18;
  I.mass = kParams.mass;
  I.gravity = kParams.gravity;
  return I;
}

// A plan at hover thrust whose roll rate ramps at `accel` rad/s^2 from t = 0 (and whose rotor
// thrusts rise linearly, to see the look-ahead).
Eigen::VectorXd ramp_plan(double t, double accel) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(19);
  x[3] = 1.0;
  x[10] = accel * std::max(t, 0.0);
  x.segment(13, 4).setConstant(kParams.mass * kParams.gravity / 4 + 0.5 * t);
  return x;
}

TEST(SetpointShaper, RotorThrustsAreThePlanOneControlPeriodAhead) {
  const loong_solver_interface I = layout();
  RotorThrustShaper shaper(I, 0.01);
  const PlanSampler plan = [](double t) { return ramp_plan(t, 10.0); };
  fcu::Setpoint sp;
  shaper.shape(plan, 0.25, plan(0.25), sp);
  ASSERT_EQ(fcu::kind_of(sp), fcu::SetpointKind::kRotorThrust);
  const auto& r = std::get<fcu::RotorThrustSetpoint>(sp);
  EXPECT_EQ(r.count, 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(r.thrust[static_cast<std::size_t>(i)], ramp_plan(0.26, 10.0)[13 + i]);
  shaper.hover(sp);
  EXPECT_DOUBLE_EQ(std::get<fcu::RotorThrustSetpoint>(sp).thrust[3],
                   kParams.mass * kParams.gravity / 4);
}

// Largest |w_x - plan w_x| over 0.1..0.3 s of a 10 rad/s^2 roll-rate ramp from t = 0, flown
// through the plant's rate-loop FCU with `delay_ticks` of command delay, by a shaper that knows
// `model`. (Before 0.1 s: the delay line's start, which no shaper can undo.)
double ramp_tracking_error(const RateLoopModel& model, int delay_ticks) {
  const loong_solver_interface I = layout();
  BodyRateShaper shaper(I, 0.01, model);
  plant::PlantConfig pc;
  pc.command_delay_ticks = delay_ticks;
  plant::PlantFcu fcu(fcu::SetpointKind::kBodyRate, pc);
  Eigen::VectorXd x0 = ramp_plan(0.0, 0.0);
  x0.segment(13, 4).setConstant(kParams.mass * kParams.gravity / 4);
  fcu.reset(x0);
  const PlanSampler plan = [](double t) { return ramp_plan(t, 10.0); };
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    fcu::Setpoint sp;
    shaper.shape(plan, k * 0.01, fcu.last_step().true_state, sp);
    EXPECT_TRUE(fcu::accepted(fcu.send(sp, plant::sim_time_point(k * 0.01))));
    fcu.update(plant::sim_time_point((k + 1) * 0.01));
    EXPECT_EQ(fcu.last_step().status, plant::PlantStatus::kOk);
    const double t = (k + 1) * 0.01;
    if (t >= 0.1 - 1e-9)
      worst = std::max(worst, std::abs(fcu.last_step().true_state[10] - plan(t)[10]));
  }
  return worst;
}

TEST(SetpointShaper, BodyRatesFollowThePlanThroughTheRateLoop) {
  RateLoopModel model;  // the plant's rate loop: kp 20/20/8
  // Without the feed-forward the first-order loop lags a ramp by accel / k = 10 / 20 rad/s.
  RateLoopModel naive = model;
  naive.bandwidth.setZero();
  const double lag = ramp_tracking_error(naive, 0);
  EXPECT_GT(lag, 0.4);
  EXPECT_LT(lag, 0.55);
  // With it, what is left is the hold of the setpoint over a tick (accel * dt / 2 = 0.05).
  EXPECT_LT(ramp_tracking_error(model, 0), 0.1);
}

TEST(SetpointShaper, DeadbeatOnTheMeasuredRateReachesThePlanEachTick) {
  RateLoopModel model;
  model.deadbeat = true;
  // The first-order loop reaches the plan's rate at each tick's end; the PID's integral and the
  // 500 Hz inner loop leave a little.
  EXPECT_LT(ramp_tracking_error(model, 0), 0.05);
  // Over a delay the measured rate says nothing about the setpoints still in flight: refused.
  model.delay = 0.03;
  EXPECT_THROW(BodyRateShaper(layout(), 0.01, model), std::invalid_argument);
}

TEST(SetpointShaper, ForwardPredictionOverTheDelayKeepsTheTracking) {
  RateLoopModel model;
  model.delay = 0.03;
  RateLoopModel blind;  // the same loop, the delay unknown to the shaper
  // 30 ms more lag: 0.3 rad/s more error on the ramp.
  EXPECT_GT(ramp_tracking_error(blind, 3), 0.25);
  EXPECT_LT(ramp_tracking_error(model, 3), 0.1);
}

TEST(SetpointShaper, BodyRateSetpointsAreClampedAndCarryThePlannedCollective) {
  const loong_solver_interface I = layout();
  RateLoopModel model;
  model.rate_limit = {1.0, 1.0, 1.0};
  BodyRateShaper shaper(I, 0.01, model);
  const PlanSampler plan = [](double t) { return ramp_plan(t, 10.0); };
  fcu::Setpoint sp;
  shaper.shape(plan, 0.5, plan(0.5), sp);
  const auto& b = std::get<fcu::BodyRateSetpoint>(sp);
  EXPECT_DOUBLE_EQ(b.rate[0], 1.0);  // 5.1 + 0.5 rad/s asked, clamped
  EXPECT_DOUBLE_EQ(b.collective, 4 * ramp_plan(0.51, 10.0)[13]);
  RateLoopModel bad = model;
  bad.delay = -0.01;
  EXPECT_THROW(BodyRateShaper(I, 0.01, bad), std::invalid_argument);
}

}  // namespace
}  // namespace loong::scenario
