// Failure analysis of a trial: the cause rule on constructed contacts, the tilt's closed form, the
// runner's records of real endings (ground, a sensed pillar, an unsensed pillar), the JSON keys
// and the failure pictures of the report folder.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/core.h>
#include <unistd.h>

#include "scenario/failure_analysis.hpp"
#include "scenario/flight_report.hpp"
#include "scenario/scenario_runner.hpp"
#include "scenario/tracking_controller.hpp"
#include "scenario_fixtures.hpp"
#include "sim/cylinder_world.hpp"

namespace loong::scenario {
namespace {

const models::QuadrotorParams kParams = models::QuadrotorParams::paper_default();

RunnerConfig fast_config() {
  RunnerConfig c;
  c.time_limit = 4.0;
  c.lidar.points_per_second = 20000;
  return c;
}

using fixtures::mission_along_y;
using fixtures::pillar_world;

// Rotor thrusts cut to zero from hover: the vehicle falls level onto the ground. It reports
// scripted diagnostics and a corridor whose floor is at z = 1 m.
class DropController final : public Controller {
 public:
  fcu::SetpointKind setpoint_kind() const override { return fcu::SetpointKind::kRotorThrust; }
  std::string name() const override { return "drop"; }
  void reset(const Mission&, const Eigen::VectorXd&) override { cycles = 0; }
  void step(const ControllerInput& in, ControllerOutput& out) override {
    ++cycles;
    out.status = ControllerStatus::kOk;
    out.setpoint = fcu::RotorThrustSetpoint{};  // four rotors at zero thrust
    out.diagnostics.solver_status = "scripted-solver";
    const Eigen::Vector3d p = in.state->segment<3>(0);
    for (int k = 0; k <= 20; ++k)
      out.diagnostics.plan.push_back(p + Eigen::Vector3d(0.0, 0.1 * k, -0.05 * k));
    corridor::add_box_faces({-5.0, -5.0, 1.0}, {5.0, 5.0, 3.0}, out.corridor);
  }
  int cycles = 0;
};

Eigen::Vector4d axis_angle_wxyz(const Eigen::Vector3d& axis, double deg) {
  const double a = deg * M_PI / 180.0;
  const Eigen::Vector3d u = axis.normalized() * std::sin(0.5 * a);
  return {std::cos(0.5 * a), u.x(), u.y(), u.z()};
}

double tilt_of(const Eigen::Vector4d& q) {
  return tilt_deg(q[0], q[1], q[2], q[3]);
}

TEST(FailureAnalysis, TiltOfAKnownAttitudeIsItsRotationAboutAHorizontalAxis) {
  EXPECT_NEAR(tilt_of(axis_angle_wxyz({1, 0, 0}, 30.0)), 30.0, 1e-9);
  EXPECT_NEAR(tilt_of(axis_angle_wxyz({1, 1, 0}, 60.0)), 60.0, 1e-9);
  EXPECT_NEAR(tilt_of(axis_angle_wxyz({0, 1, 0}, 120.0)), 120.0, 1e-9);
  EXPECT_NEAR(tilt_of(axis_angle_wxyz({0, 0, 1}, 45.0)), 0.0, 1e-6);  // yaw only
  // Yaw 90 deg then roll 40 deg about the body x axis: the tilt is the roll.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(40.0 * M_PI / 180.0, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(tilt_deg(q.w(), q.x(), q.y(), q.z()), 40.0, 1e-9);
  // An unnormalised quaternion (x2) gives the same angle; upside down is 180.
  EXPECT_NEAR(tilt_of(2.0 * axis_angle_wxyz({1, 0, 0}, 30.0)), 30.0, 1e-9);
  EXPECT_NEAR(tilt_of(axis_angle_wxyz({1, 0, 0}, 180.0)), 180.0, 1e-6);
}

TEST(FailureAnalysis, CauseRuleOnConstructedContacts) {
  SensedCloud sensed(0.1, 2.0);
  const std::vector<Eigen::Vector3d> pts{{0.05, 5.05, 1.55}};
  sensed.insert(pts);
  const FailureConfig cfg;  // ground band 0.15, sensed margin 0.3
  const double r = 0.2;
  // 0.4 m from the sensed point (<= 0.2 + 0.3): the obstacle had been sensed.
  EXPECT_EQ(classify_collision({0.05, 4.65, 1.55}, r, sensed, cfg), FailureCause::kObstacle);
  EXPECT_NEAR(nearest_sensed_distance(sensed, {0.05, 4.65, 1.55}, 1.0), 0.4, 1e-12);
  // 0.6 m away: nothing sensed near the contact.
  EXPECT_EQ(classify_collision({0.05, 4.45, 1.55}, r, sensed, cfg),
            FailureCause::kUnobservedObstacle);
  EXPECT_TRUE(std::isinf(nearest_sensed_distance(sensed, {0.05, 4.45, 1.55}, 0.5)));
  // Contact centre 0.35 m above the ground is the ground (0.2 + 0.15), 0.36 m is not.
  EXPECT_EQ(classify_collision({3.0, 0.0, 0.35}, r, sensed, cfg), FailureCause::kGround);
  EXPECT_EQ(classify_collision({3.0, 0.0, 0.36}, r, sensed, cfg),
            FailureCause::kUnobservedObstacle);
  // The ground wins over a sensed point right next to the contact.
  const std::vector<Eigen::Vector3d> low{{3.0, 0.0, 0.1}};
  sensed.insert(low);
  EXPECT_EQ(classify_collision({3.0, 0.0, 0.3}, r, sensed, cfg), FailureCause::kGround);
  // A raised ground plane moves the band with it.
  FailureConfig raised = cfg;
  raised.ground_z = 1.0;
  EXPECT_EQ(classify_collision({0.05, 4.65, 1.3}, r, sensed, raised), FailureCause::kGround);
}

TrialResult drop_trial(CampaignResult* campaign = nullptr) {
  static const sim::CylinderWorld ground({}, true, "ground only");
  ScenarioRunner runner(ground, fast_config());
  DropController ctl;
  if (campaign) {
    *campaign = runner.run_campaign(ctl, mission_along_y(10.0), 1, 1,
                                    {.start_radius = 0.0, .yaw_range = 0.0});
    return campaign->trials[0];
  }
  return runner.run_trial(ctl, mission_along_y(10.0));
}

TEST(FailureAnalysis, ALevelFallOntoTheGroundIsGroundWithTheLastDiagnostics) {
  const TrialResult r = drop_trial();
  ASSERT_EQ(r.log.outcome, TrialOutcome::kCollision) << r.log.message;
  ASSERT_TRUE(r.failure.has_value());
  const TrialFailure& f = *r.failure;
  EXPECT_EQ(f.cause, FailureCause::kGround);
  // The sphere (0.2 m) touches z = 0 with its centre at 0.2 m, below the start.
  EXPECT_NEAR(f.position.z(), 0.2, 0.01);
  EXPECT_NEAR(f.position.head<2>().norm(), 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(f.time, r.log.end_time);
  // Free fall from 1.5 to 0.2 m takes sqrt(2 * 1.3 / g) = 0.515 s; the rotors' lag adds a bit.
  EXPECT_GT(f.time, 0.515);
  EXPECT_LT(f.time, 0.75);
  // The speed is the last sample's, at most the drag-free sqrt(2 g 1.3) = 5.05 m/s.
  EXPECT_DOUBLE_EQ(f.speed, r.log.samples.back().velocity.norm());
  EXPECT_GT(f.speed, 3.5);
  EXPECT_LT(f.speed, std::sqrt(2.0 * kParams.gravity * 1.3) + 0.05);
  EXPECT_LT(f.tilt_deg, 1.0);  // no torque: it falls level
  // The touched point is the ground plane right below the contact centre.
  ASSERT_TRUE(f.obstacle_point.has_value());
  EXPECT_NEAR(f.obstacle_point->z(), 0.0, 0.01);
  EXPECT_NEAR((f.obstacle_point->head<2>() - f.position.head<2>()).norm(), 0.0, 0.01);
  EXPECT_EQ(f.last_solver_status, "scripted-solver");
  EXPECT_EQ(f.last_frontend_status, "");
  // Per-sample collective and tilt: hover at t = 0 is g, the tilt of the last sample is f's.
  EXPECT_NEAR(r.log.samples.front().collective, kParams.gravity, 1e-9);
  EXPECT_DOUBLE_EQ(r.log.samples.back().tilt_deg, f.tilt_deg);
  EXPECT_LT(r.log.samples.back().collective, 0.5 * kParams.gravity);  // thrust decayed
  // Corridor floor at z = 1: cycles below 1 - tolerance are outside.
  int below = 0;
  for (std::size_t i = 1; i < r.log.samples.size(); ++i)
    below += r.log.samples[i].position.z() < 1.0 - fast_config().corridor_tolerance;
  EXPECT_GT(below, 10);
  EXPECT_EQ(r.metrics.corridor_violations, below);
  // The ring keeps the last 50 cycles, newest last, with the controller's plan and corridor.
  const int cycles = r.metrics.cycles;
  ASSERT_GT(cycles, 50);
  ASSERT_EQ(r.log.recent.size(), 50u);
  const CycleSnapshot& newest = r.log.recent[49];
  const CycleSnapshot& oldest = r.log.recent[0];
  EXPECT_NEAR(newest.time - oldest.time, 49 * 0.01, 1e-9);
  EXPECT_NEAR(newest.time, (cycles - 1) * 0.01, 1e-9);
  ASSERT_EQ(newest.plan.size(), 21u);
  EXPECT_NEAR(newest.plan[20].y() - newest.plan[0].y(), 2.0, 1e-12);
  EXPECT_EQ(newest.corridor.size(), 6);
  EXPECT_DOUBLE_EQ(newest.position.z(), r.log.samples.back().position.z());
}

TEST(FailureAnalysis, APillarSeenOnTheWayInIsAnObstacleAnUnseenOneIsUnobserved) {
  const auto world = pillar_world();
  TrackingController ctl(kParams, {});
  {
    ScenarioRunner runner(*world, fast_config());
    const TrialResult r = runner.run_trial(ctl, mission_along_y(10.0));
    ASSERT_EQ(r.log.outcome, TrialOutcome::kCollision) << r.log.message;
    ASSERT_TRUE(r.failure.has_value());
    EXPECT_EQ(r.failure->cause, FailureCause::kObstacle);
    EXPECT_NEAR(r.failure->position.y(), 3.8, 0.05);  // sphere touches the surface at y = 4
    EXPECT_LE(r.failure->nearest_sensed, 0.2 + 0.3);
    EXPECT_GE(r.failure->nearest_sensed, 0.2 - 0.1);  // the points are on the surface
    EXPECT_FALSE(r.sensed_near_failure.empty());
    // The touched point is on the pillar's surface (radius 1 about (0, 5)), facing the vehicle.
    ASSERT_TRUE(r.failure->obstacle_point.has_value());
    const Eigen::Vector3d& o = *r.failure->obstacle_point;
    EXPECT_NEAR((o.head<2>() - Eigen::Vector2d(0.0, 5.0)).norm(), 1.0, 0.01);
    EXPECT_NEAR(o.y(), 4.0, 0.05);
    // About the robot radius: the sweep reports the first bisection point inside the radius,
    // not the first touch, so the contact centre lies up to a few cm inside (0.177 m here).
    EXPECT_NEAR((o - r.failure->position).norm(), 0.2, 0.03);
  }
  RunnerConfig blind = fast_config();
  blind.lidar_enabled = false;
  ScenarioRunner runner(*world, blind);
  CampaignResult c = runner.run_campaign(ctl, mission_along_y(10.0), 1, 1,
                                         {.start_radius = 0.0, .yaw_range = 0.0});
  const TrialResult& r = c.trials[0];
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->cause, FailureCause::kUnobservedObstacle);
  EXPECT_TRUE(std::isinf(r.failure->nearest_sensed));
  // JSON: the failure record and the corridor key, with the numbers of the log.
  ReportContext ctx;
  const nlohmann::json j = campaign_json(c, ctx)["per_trial"][0];
  ASSERT_TRUE(j.contains("failure"));
  const nlohmann::json& f = j["failure"];
  EXPECT_EQ(f["cause"], "unobserved_obstacle");
  EXPECT_DOUBLE_EQ(f["time"].get<double>(), r.log.end_time);
  EXPECT_DOUBLE_EQ(f["position"][1].get<double>(), r.log.end_position.y());
  EXPECT_NEAR(f["position"][1].get<double>(), 3.8, 0.05);
  EXPECT_DOUBLE_EQ(f["speed"].get<double>(), r.log.samples.back().velocity.norm());
  EXPECT_DOUBLE_EQ(f["tilt_deg"].get<double>(), r.log.samples.back().tilt_deg);
  EXPECT_GT(f["tilt_deg"].get<double>(), 1.0);  // the tracker pitches to brake / accelerate
  EXPECT_EQ(f["last_solver_status"], "");       // the tracker has no solver
  EXPECT_EQ(f["last_frontend_status"], "");
  EXPECT_TRUE(f["nearest_sensed_distance"].is_null());
  ASSERT_EQ(f["obstacle_point"].size(), 3u);
  EXPECT_NEAR(f["obstacle_point"][1].get<double>(), 4.0, 0.05);
  EXPECT_EQ(j["corridor_outside_cycles"], 0);
  EXPECT_EQ(j["corridor_violations"], 0);
}

TEST(FailureAnalysis, OtherEndingsAndSuccessHaveTheirCause) {
  sim::EmptyWorld world;
  RunnerConfig c = fast_config();
  c.time_limit = 0.5;
  ScenarioRunner runner(world, c);
  TrackingController ctl(kParams, {});
  TrialResult r = runner.run_trial(ctl, mission_along_y(50.0));
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->cause, FailureCause::kTimeLimit);
  EXPECT_DOUBLE_EQ(r.failure->position.y(), r.log.samples.back().position.y());
  c.time_limit = 8.0;
  ScenarioRunner long_runner(world, c);
  r = long_runner.run_trial(ctl, mission_along_y(10.0));
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal);
  EXPECT_FALSE(r.failure.has_value());
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FailureReport, AFailedTrialGetsTopSideAndProfilePicturesAndASummaryRow) {
  CampaignResult c;
  const TrialResult t = drop_trial(&c);
  ASSERT_TRUE(t.failure.has_value());
  ReportContext ctx;
  ctx.world_spec = "ground";
  ctx.mass = kParams.mass;
  ctx.collective_limit = 33.0;
  const sim::CylinderWorld ground({}, true, "ground only");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("loong_failure_report_{}", ::getpid());
  write_report_folder(dir.string(), c, ctx, ground);
  for (const char* name : {"failure_0_top.svg", "failure_0_side.svg", "failure_0_profile.svg"}) {
    const std::string svg = slurp(dir / name);
    ASSERT_GT(svg.size(), 1000u) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
    // The failure label carries the cause, the time and the speed of the record.
    EXPECT_NE(
        svg.find(fmt::format("ground at {:.2f} s, {:.1f} m/s", t.failure->time, t.failure->speed)),
        std::string::npos)
        << name;
  }
  EXPECT_NE(slurp(dir / "failure_0_profile.svg").find("limit 33.0 m/s^2"), std::string::npos);
  // The side view shows the corridor (floor at z = 1 in the plane): one polygon per distinct
  // corridor, here one.
  const std::string side = slurp(dir / "failure_0_side.svg");
  EXPECT_NE(side.find("stroke=\"#2b5d99\""), std::string::npos);
  const std::string md = slurp(dir / "summary.md");
  EXPECT_NE(md.find("## Failures"), std::string::npos);
  EXPECT_NE(md.find(fmt::format("| 0 | ground | {:.2f} |", t.failure->time)), std::string::npos);
  EXPECT_NE(md.find("scripted-solver"), std::string::npos);
  EXPECT_NE(md.find(fmt::format("| {} | `failure_0_top.svg`", t.metrics.corridor_violations)),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(FailureReport, ASuccessfulCampaignHasNoFailurePictures) {
  sim::EmptyWorld world;
  ScenarioRunner runner(world, fast_config());
  TrackingController ctl(kParams, {});
  const CampaignResult c = runner.run_campaign(ctl, mission_along_y(10.0), 1, 1,
                                               {.start_radius = 0.0, .yaw_range = 0.0});
  ASSERT_EQ(c.metrics.successes, 1);
  ReportContext ctx;
  ctx.mass = kParams.mass;
  ctx.collective_limit = 33.0;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("loong_success_report_{}", ::getpid());
  write_report_folder(dir.string(), c, ctx, world);
  EXPECT_FALSE(std::filesystem::exists(dir / "failure_0_top.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "top_view.svg"));
  EXPECT_EQ(slurp(dir / "summary.md").find("## Failures"), std::string::npos);
  EXPECT_TRUE(campaign_json(c, ctx)["per_trial"][0]["failure"].is_null());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace loong::scenario
