// The trial loop: how trials end (goal, collision, time limit, solver failure, bad command), the
// LiDAR feed the controller sees, and the mission checks.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "scenario/scenario_runner.hpp"
#include "scenario/tracking_controller.hpp"
#include "scenario_fixtures.hpp"
#include "sim/cylinder_world.hpp"

namespace loong::scenario {
namespace {

const models::QuadrotorParams kParams = models::QuadrotorParams::paper_default();

RunnerConfig fast_config() {
  RunnerConfig c;
  c.time_limit = 8.0;
  c.lidar.points_per_second = 20000;  // a tenth of the Mid-360: enough to test the feed
  return c;
}

using fixtures::mission_along_y;
using fixtures::pillar_world;

TEST(ScenarioRunner, TrackingFlightEndsAtTheGoalSlowlyAndOnTime) {
  sim::EmptyWorld world;
  ScenarioRunner runner(world, fast_config());
  TrackingController ctl(kParams, {});
  const Mission m = mission_along_y(10.0);
  const TrialResult r = runner.run_trial(ctl, m);
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  const TrialSample& last = r.log.samples.back();
  EXPECT_LE((last.position - m.goal).norm(), runner.config().goal_radius);
  EXPECT_LE(last.velocity.norm(), runner.config().goal_speed);
  // The reference takes L/v + v/a = 2 + 5/3 s to arrive; the goal region (1 m, 1 m/s) is
  // entered a little before, and the tracker lags the reference by well under a second.
  EXPECT_GT(r.log.end_time, 2.5);
  EXPECT_LT(r.log.end_time, 4.5);
  EXPECT_DOUBLE_EQ(last.time, r.log.end_time);
  EXPECT_TRUE(r.metrics.success);
  EXPECT_NEAR(r.metrics.peak_speed, 5.0, 0.5);
  EXPECT_TRUE(std::isinf(r.metrics.min_clearance));  // empty world
  // Hover needs m g of the 4 x 12.79 N: the ratio is at least 9.81 / 33.
  EXPECT_GT(r.metrics.max_thrust_ratio, 9.81 / 33.0 - 1e-6);
  EXPECT_LT(r.metrics.max_thrust_ratio, 1.0);
  EXPECT_EQ(r.metrics.cycles, static_cast<int>(r.log.samples.size()) - 1);
}

TEST(ScenarioRunner, FlyingIntoAPillarEndsInCollisionAtItsSurface) {
  const auto world = pillar_world();
  ScenarioRunner runner(*world, fast_config());
  TrackingController ctl(kParams, {});
  const TrialResult r = runner.run_trial(ctl, mission_along_y(10.0));
  ASSERT_EQ(r.log.outcome, TrialOutcome::kCollision) << r.log.message;
  // Contact when the robot sphere (0.2 m) touches the pillar (surface at y = 4): y ~ 3.8.
  const TrialSample& last = r.log.samples.back();
  EXPECT_NEAR(last.position.y(), 3.8, 0.1);
  EXPECT_LE(last.clearance, runner.config().robot_radius);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_GT(r.lidar_frames, 5u);
  EXPECT_GT(r.sensed_points, 100u);  // the pillar was seen on the way in
}

TEST(ScenarioRunner, TimeLimitEndsTheTrialAfterExactlyItsTicks) {
  sim::EmptyWorld world;
  RunnerConfig c = fast_config();
  c.time_limit = 1.0;
  ScenarioRunner runner(world, c);
  TrackingController ctl(kParams, {});
  const TrialResult r = runner.run_trial(ctl, mission_along_y(50.0));
  EXPECT_EQ(r.log.outcome, TrialOutcome::kTimeLimit);
  EXPECT_EQ(r.log.samples.size(), 101u);  // initial + 100 ticks of 10 ms
  EXPECT_NEAR(r.log.end_time, 1.0, 1e-12);
  EXPECT_NEAR(r.log.samples.back().time, 1.0, 1e-12);
}

// A controller whose status and command are scripted; it records the LiDAR feed it saw.
class ScriptedController final : public Controller {
 public:
  ControllerStatus status = ControllerStatus::kOk;
  bool nan_command = false;
  int cycles = 0;
  std::vector<int> frame_cycles;
  std::vector<std::size_t> sensed_sizes;

  fcu::SetpointKind setpoint_kind() const override { return fcu::SetpointKind::kBodyRate; }
  std::string name() const override { return "scripted"; }
  void reset(const Mission&, const Eigen::VectorXd&) override { cycles = 0; }
  void step(const ControllerInput& in, ControllerOutput& out) override {
    if (in.frame) frame_cycles.push_back(cycles);
    sensed_sizes.push_back(in.sensed->size());
    ++cycles;
    out.status = status;
    out.message = "scripted";
    fcu::BodyRateSetpoint sp;                                                     // zero rates
    sp.collective = nan_command ? std::nan("") : kParams.mass * kParams.gravity;  // hover
    out.setpoint = sp;
  }
};

TEST(ScenarioRunner, FallbacksBeyondTheLimitAndFailuresEndAsSolverFailure) {
  sim::EmptyWorld world;
  RunnerConfig c = fast_config();
  c.max_fallback_cycles = 5;
  ScenarioRunner runner(world, c);
  ScriptedController ctl;
  ctl.status = ControllerStatus::kFallback;
  TrialResult r = runner.run_trial(ctl, mission_along_y(10.0));
  EXPECT_EQ(r.log.outcome, TrialOutcome::kSolverFailure);
  EXPECT_EQ(ctl.cycles, 6);  // five fallbacks flown, the sixth ends the trial
  EXPECT_EQ(r.metrics.fallback_cycles, 5);

  ctl.status = ControllerStatus::kFailed;
  r = runner.run_trial(ctl, mission_along_y(10.0));
  EXPECT_EQ(r.log.outcome, TrialOutcome::kSolverFailure);
  EXPECT_EQ(ctl.cycles, 1);
  EXPECT_NE(r.log.message.find("scripted"), std::string::npos);

  ctl.status = ControllerStatus::kOk;
  ctl.nan_command = true;
  r = runner.run_trial(ctl, mission_along_y(10.0));
  EXPECT_EQ(r.log.outcome, TrialOutcome::kSolverFailure);
  EXPECT_NE(r.log.message.find("not finite"), std::string::npos);
}

TEST(ScenarioRunner, LidarFramesArriveEveryTenthCycleAndAccumulate) {
  const auto world = pillar_world();
  RunnerConfig c = fast_config();
  c.time_limit = 0.5;
  ScenarioRunner runner(*world, c);
  ScriptedController ctl;  // hovers at the start, 3.8 m from the pillar
  runner.run_trial(ctl, mission_along_y(10.0));
  EXPECT_EQ(ctl.frame_cycles, (std::vector<int>{0, 10, 20, 30, 40}));
  ASSERT_EQ(ctl.sensed_sizes.size(), 50u);
  EXPECT_GT(ctl.sensed_sizes[0], 0u);  // the first cycle already sees the first frame
  EXPECT_GE(ctl.sensed_sizes[49], ctl.sensed_sizes[0]);
  EXPECT_EQ(ctl.sensed_sizes[9], ctl.sensed_sizes[0]);  // nothing new between frames
}

TEST(ScenarioRunner, StartOrGoalInsideAnObstacleIsRejectedByName) {
  const auto world = pillar_world();
  ScenarioRunner runner(*world, fast_config());
  TrackingController ctl(kParams, {});
  Mission m = mission_along_y(10.0);
  m.start = {0.0, 5.0, 1.5};  // the pillar's axis
  try {
    runner.run_trial(ctl, m);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("start (0, 5, 1.5) is inside an obstacle"),
              std::string::npos)
        << e.what();
  }
  m = mission_along_y(10.0);
  m.goal = {0.9, 5.0, 1.5};
  EXPECT_THROW(runner.run_trial(ctl, m), std::invalid_argument);
}

TEST(ScenarioRunner, RejectsAConfigurationWhoseLidarRateDoesNotDivideTheControlRate) {
  sim::EmptyWorld world;
  RunnerConfig c;
  c.lidar.frame_rate = 30.0;
  EXPECT_THROW(ScenarioRunner(world, c), std::invalid_argument);
  c = RunnerConfig{};
  c.time_limit = -1.0;
  EXPECT_THROW(ScenarioRunner(world, c), std::invalid_argument);
}

TEST(Mission, TrialStartsStayWithinTwoMetresAndTenDegreesAndFollowTheSeed) {
  sim::EmptyWorld world;
  const Mission nominal = mission_along_y(100.0);
  const auto a = make_trials(nominal, 50, 7, {}, world, 0.2);
  const auto b = make_trials(nominal, 50, 7, {}, world, 0.2);
  const auto c = make_trials(nominal, 50, 8, {}, world, 0.2);
  ASSERT_EQ(a.size(), 50u);
  double max_r = 0.0, max_yaw = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    max_r = std::max(max_r, (a[i].start - nominal.start).norm());
    max_yaw = std::max(max_yaw, std::abs(a[i].yaw - nominal.yaw));
    EXPECT_DOUBLE_EQ(a[i].start.z(), nominal.start.z());
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].goal, nominal.goal);
  }
  EXPECT_LE(max_r, 2.0);
  EXPECT_GT(max_r, 1.5);  // 50 uniform draws over the disc reach its outer ring
  EXPECT_LE(max_yaw, 10.0 * M_PI / 180.0);
  EXPECT_GT(max_yaw, 8.0 * M_PI / 180.0);
  EXPECT_NE(a[0].start, c[0].start);
  // One trial: the nominal mission itself.
  EXPECT_EQ(make_trials(nominal, 1, 7, {}, world, 0.2)[0].start, nominal.start);
}

TEST(Mission, HoverStateCarriesTheWeightWithoutTorque) {
  Mission m = mission_along_y(1.0);
  m.yaw = 0.3;
  const Eigen::VectorXd x = hover_state(kParams, m);
  EXPECT_NEAR(x.segment(13, 4).sum(), kParams.mass * kParams.gravity, 1e-9);
  EXPECT_LT((kParams.torque_map() * x.segment(13, 4)).norm(), 1e-9);
  EXPECT_NEAR(2.0 * std::atan2(x[6], x[3]), 0.3, 1e-12);
}

}  // namespace
}  // namespace loong::scenario
