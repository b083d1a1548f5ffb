// Body-rate flight (issue 15, item 2): the MPCC flies the empty-world 100 m front-end mission
// through the plant's rate-loop FCU model (body-rate PID + mixer) and must arrive within 10 % of
// the same mission flown with rotor thrusts. The yardstick is the rotor-thrust flight itself,
// flown here; without the shaper's rate-loop inversion (the plan's w as it is) the flight is
// worse, which is what the shaper is for.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "airframe/airframe.hpp"
#include "scenario/frontend_reference.hpp"
#include "scenario/mpcc_controller.hpp"
#include "scenario/scenario_runner.hpp"
#include "sim/world_spec.hpp"

namespace loong::scenario {
namespace {

TrialResult fly(solver::MpccSolver& solver, fcu::SetpointKind kind, const RateLoopModel& model) {
  const airframe::Airframe af = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  RunnerConfig rc;
  rc.plant.params = af.params;
  rc.model = plant_model_of(solver.iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.time_limit = 10.0;
  rc.lidar_enabled = false;
  sim::EmptyWorld world;
  ScenarioRunner runner(world, rc);
  FrontEndReference ref(frontend_reference_config(solver.iface(), 0.2, 0.1, 90.0));
  MpccControllerConfig mc = mpcc_controller_config(af);
  mc.tilt_max = 85.0 * std::numbers::pi / 180.0;  // loong sim's default
  mc.setpoint = kind;
  mc.rate_loop = model;
  MpccController ctl(solver, ref, mc);
  Mission m;
  m.start = {0.0, -50.0, 1.5};
  m.goal = {0.0, 50.0, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  return runner.run_trial(ctl, m);
}

TEST(MpccMission, BodyRatesThroughTheRateLoopArriveWithinTenPercentOfRotorThrusts) {
  solver::MpccSolver solver =
      solver::MpccSolver::from_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  const RateLoopModel model;  // the plant's rate loop (kp 20/20/8 1/s), no delay
  const TrialResult rotor = fly(solver, fcu::SetpointKind::kRotorThrust, model);
  const TrialResult rate = fly(solver, fcu::SetpointKind::kBodyRate, model);
  RateLoopModel naive = model;
  naive.bandwidth.setZero();
  const TrialResult plain = fly(solver, fcu::SetpointKind::kBodyRate, naive);
  std::printf(
      "rotor thrusts %.2f s (%s), body rates %.2f s (%s, ratio %.3f), plan's w as is %.2f s "
      "(%s)\n",
      rotor.log.end_time, to_string(rotor.log.outcome), rate.log.end_time,
      to_string(rate.log.outcome), rate.log.end_time / rotor.log.end_time, plain.log.end_time,
      to_string(plain.log.outcome));
  ASSERT_EQ(rotor.log.outcome, TrialOutcome::kGoal) << rotor.log.message;
  ASSERT_EQ(rate.log.outcome, TrialOutcome::kGoal) << rate.log.message;
  EXPECT_LE(rate.log.end_time, 1.10 * rotor.log.end_time);
  EXPECT_LE(rate.metrics.max_thrust_ratio, 1.0 + 1e-9);
  // The plan's w as it is lags the plan by 1/k = 50 ms: slower, or no arrival at all.
  EXPECT_TRUE(plain.log.outcome != TrialOutcome::kGoal || plain.log.end_time > rate.log.end_time)
      << plain.log.end_time;
}

}  // namespace
}  // namespace loong::scenario
