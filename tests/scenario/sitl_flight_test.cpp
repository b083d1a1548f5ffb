// Software in the loop (plant/sitl_fcu.hpp): the MPCC flies the empty-world 100 m mission with
// body rates through the runtime's own wire link and a real local socket into the simulator
// playing the FCU, Betaflight over MSP/TCP and PX4 over MAVLink/UDP; the oracle is the same
// flight with the rate-loop FCU in process (plant::PlantFcu). Lock step: one setpoint frame per
// control tick, so neither flight depends on the machine's load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "airframe/airframe.hpp"
#include "plant/sitl_fcu.hpp"
#include "scenario/mpcc_controller.hpp"
#include "scenario/polyline_reference.hpp"
#include "scenario/scenario_runner.hpp"
#include "sim/world_spec.hpp"

namespace loong::scenario {
namespace {

struct Wire {
  bool sitl = false;
  plant::SitlProtocol protocol = plant::SitlProtocol::kMsp;
};

struct Flown {
  TrialResult result;
};

Flown fly(solver::MpccSolver& solver, const Wire& wire) {
  const airframe::Airframe af = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  RunnerConfig rc;
  rc.plant.params = af.params;
  rc.model = plant_model_of(solver.iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.time_limit = 8.0;
  rc.lidar_enabled = false;
  Flown out;
  if (wire.sitl)
    rc.fcu = [&](fcu::SetpointKind kind, const plant::PlantConfig& pc,
                 const plant::GeneratedModelFunctions& m) -> std::unique_ptr<plant::SimulatedFcu> {
      EXPECT_EQ(kind, fcu::SetpointKind::kBodyRate);
      plant::SitlConfig sc;
      sc.protocol = wire.protocol;
      sc.port = 0;  // a free port: tests run in parallel
      return std::make_unique<plant::SitlFcu>(sc, pc, m);
    };
  sim::EmptyWorld world;
  ScenarioRunner runner(world, rc);
  PolylineReferenceConfig prc;
  prc.corridor.max_faces = solver.iface().ng - 1;
  PolylineReference ref({}, prc);
  MpccControllerConfig mc = mpcc_controller_config(af);
  mc.setpoint = fcu::SetpointKind::kBodyRate;
  mc.tilt_max = 85.0 * std::numbers::pi / 180.0;  // loong sim's default
  MpccController ctl(solver, ref, mc);
  Mission m;
  m.start = {0.0, -50.0, 1.5};
  m.goal = {0.0, 50.0, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  out.result = runner.run_trial(ctl, m);
  return out;
}

double rms_position_gap(const TrialLog& a, const TrialLog& b) {
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    s += (a.samples[i].position - b.samples[i].position).squaredNorm();
  return std::sqrt(s / double(n));
}

class SitlFlight : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    solver_ = std::make_unique<solver::MpccSolver>(
        solver::MpccSolver::from_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml"));
    in_process_ = std::make_unique<Flown>(fly(*solver_, {}));
  }
  static void TearDownTestSuite() {
    in_process_.reset();
    solver_.reset();
  }
  static std::unique_ptr<solver::MpccSolver> solver_;
  static std::unique_ptr<Flown> in_process_;
};
std::unique_ptr<solver::MpccSolver> SitlFlight::solver_;
std::unique_ptr<Flown> SitlFlight::in_process_;

TEST_F(SitlFlight, MspOverTcpArrivesLikeTheInProcessRateLoop) {
  const TrialResult& ref = in_process_->result;
  ASSERT_EQ(ref.log.outcome, TrialOutcome::kGoal) << ref.log.message;
  const Flown f = fly(*solver_, {.sitl = true, .protocol = plant::SitlProtocol::kMsp});
  const TrialResult& r = f.result;
  std::printf("in process %.2f s, MSP/TCP %.2f s, rms position gap %.4f m\n", ref.log.end_time,
              r.log.end_time, rms_position_gap(ref.log, r.log));
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  // Integer microseconds on the wire (0.4 deg/s per us of stick, ~0.06 N per us of throttle):
  // the same flight within a few ticks and centimetres.
  EXPECT_NEAR(r.log.end_time, ref.log.end_time, 0.05);
  EXPECT_LT(rms_position_gap(ref.log, r.log), 0.1);
  EXPECT_NEAR(r.metrics.peak_speed, ref.metrics.peak_speed, 0.1 * ref.metrics.peak_speed);
}

TEST_F(SitlFlight, MavlinkOverUdpArrivesLikeTheInProcessRateLoop) {
  const TrialResult& ref = in_process_->result;
  ASSERT_EQ(ref.log.outcome, TrialOutcome::kGoal) << ref.log.message;
  const Flown f = fly(*solver_, {.sitl = true, .protocol = plant::SitlProtocol::kMavlink});
  const TrialResult& r = f.result;
  std::printf("in process %.2f s, MAVLink/UDP %.2f s, rms position gap %.6f m\n", ref.log.end_time,
              r.log.end_time, rms_position_gap(ref.log, r.log));
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  // float32 rates and normalised thrust: the same flight to the tick, micrometres apart.
  EXPECT_NEAR(r.log.end_time, ref.log.end_time, 0.015);
  EXPECT_LT(rms_position_gap(ref.log, r.log), 1e-3);
}

// The wire's safety rules in lock step, judged at the simulated FCU (what arrived over the
// socket): a NaN setpoint never reaches it, and when setpoints stop the link's watchdog trips
// after 100 ms of simulated time and the FCU is told to level at the failsafe collective.
TEST(SitlFcu, NanNeverReachesTheFcuAndStaleSetpointsEndInItsAngleModeFailsafe) {
  for (const auto protocol : {plant::SitlProtocol::kMsp, plant::SitlProtocol::kMavlink}) {
    plant::SitlConfig sc;
    sc.protocol = protocol;
    plant::SitlFcu fcu(sc, plant::PlantConfig{});
    const models::QuadrotorParams p = models::QuadrotorParams::paper_default();
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(p.nx());
    x0[3] = 1.0;
    x0[2] = 10.0;
    x0.segment(13, 4).setConstant(p.mass * p.gravity / 4);
    fcu.reset(x0);
    ASSERT_EQ(fcu.state().phase, fcu::LinkPhase::kArmed);
    ASSERT_TRUE(fcu.server().command().armed);
    const double hover = p.mass * p.gravity;
    fcu::BodyRateSetpoint sp;
    sp.rate = {0.5, 0.0, 0.0};
    sp.collective = hover;
    int k = 0;
    for (; k < 5; ++k) {
      ASSERT_TRUE(fcu::accepted(fcu.send(sp, plant::sim_time_point(k * 0.01))));
      fcu.update(plant::sim_time_point((k + 1) * 0.01));
    }
    const double roll_rate = fcu.applied_command().body_rate.x();
    EXPECT_NEAR(roll_rate, 0.5, 0.01);  // the stick or float32 resolution
    EXPECT_NEAR(fcu.applied_command().collective * p.mass, hover, 0.05);
    fcu::BodyRateSetpoint bad = sp;
    bad.rate[1] = std::nan("");
    EXPECT_EQ(fcu.send(bad, plant::sim_time_point(k * 0.01)),
              fcu::SetpointStatus::kRejectedNonFinite);
    fcu.update(plant::sim_time_point(++k * 0.01));
    EXPECT_EQ(fcu.applied_command().body_rate.x(), roll_rate);  // the last good one stays
    EXPECT_TRUE(fcu.applied_command().body_rate.allFinite());
    // No setpoint since tick 4 (t = 0.04 s): failsafe once 100 ms have passed.
    for (; k < 20; ++k) fcu.update(plant::sim_time_point((k + 1) * 0.01));
    EXPECT_EQ(fcu.state().phase, fcu::LinkPhase::kFailsafe);
    EXPECT_TRUE(fcu.server().command().level);
    EXPECT_NEAR(fcu.server().command().setpoint.collective, 0.9 * hover, 0.05);
    EXPECT_EQ(fcu.last_step().status, plant::PlantStatus::kOk);
  }
}

}  // namespace
}  // namespace loong::scenario
