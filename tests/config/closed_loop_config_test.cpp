// The runtime config turned into module configs: the solver shape the generator gives an
// airframe equals the built solver's (so `loong plan`, which builds no solver, plans with the
// horizon and corridor rows `loong sim` flies), the front-end config's derived numbers (corridor
// radius, map inflation, LiDAR pattern, observed-space limit), and the map window.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "airframe/airframe.hpp"
#include "config/closed_loop_config.hpp"
#include "config/frontend_config_json.hpp"

extern "C" const loong_solver_interface* loong_default_interface(void);

namespace {

using loong::config::RuntimeConfig;

TEST(ClosedLoopConfig, AirframeShapeEqualsTheGeneratedSolver) {
  const auto af =
      loong::airframe::load_airframe(std::string(LOONG_SOURCE_DIR) + "/airframes/default.yaml");
  const loong::config::SolverShape built = loong::config::shape_of(*loong_default_interface());
  EXPECT_EQ(loong::config::shape_of(af), built);
  EXPECT_EQ(built.horizon, 20);
  EXPECT_DOUBLE_EQ(built.dt, 0.03);
  EXPECT_EQ(built.corridor_last, 10);
  EXPECT_EQ(built.rows, 16);
}

TEST(ClosedLoopConfig, DefaultFrontEndIsWhatSimFlewBefore) {
  const auto fc = loong::config::frontend_config(
      RuntimeConfig{}, loong::config::shape_of(*loong_default_interface()), "/w/mlp.bin");
  const double s3 = std::sqrt(3.0);
  // robot 0.2 + half a 0.1 m voxel diagonal + clearance 0.1; inflation one voxel diagonal more.
  EXPECT_NEAR(fc.front_end.corridor.robot_radius, 0.2 + 0.05 * s3 + 0.1, 1e-12);
  EXPECT_NEAR(fc.front_end.fallback_robot_radius, 0.2 + 0.05 * s3, 1e-12);
  EXPECT_NEAR(fc.map.inflation_radius, 0.3 + 0.15 * s3, 1e-12);
  EXPECT_DOUBLE_EQ(fc.map.window_size.x(), 90.0);
  EXPECT_DOUBLE_EQ(fc.map.window_size.y(), 90.0);
  EXPECT_EQ(fc.front_end.horizon_N, 20);
  EXPECT_EQ(fc.front_end.corridor_G, 10);
  EXPECT_EQ(fc.front_end.corridor.max_faces, 15);  // one of 16 rows is the tilt bound's
  EXPECT_DOUBLE_EQ(fc.front_end.allocation.max_speed, 20.0);
  EXPECT_DOUBLE_EQ(fc.front_end.allocation.max_acceleration, 15.0);
  EXPECT_EQ(fc.front_end.astar.clearance_voxels, 3);  // 0.3 m of 0.1 m voxels
  EXPECT_DOUBLE_EQ(fc.front_end.astar.clearance_penalty, 0.5);
  EXPECT_DOUBLE_EQ(fc.front_end.astar.z_min, 1.0);  // A* in the flight band, as sim flies
  EXPECT_DOUBLE_EQ(fc.front_end.astar.z_max, 3.5);
  EXPECT_TRUE(fc.front_end.time_allocation_weights.empty());  // heuristic
  EXPECT_DOUBLE_EQ(fc.z_min, 1.0);
  EXPECT_DOUBLE_EQ(fc.z_max, 3.5);
  ASSERT_TRUE(fc.limit_to_observed);
  ASSERT_TRUE(fc.lidar.has_value());
  EXPECT_EQ(fc.lidar->rings, 594);     // 178 deg / 0.3 + 1
  EXPECT_EQ(fc.lidar->columns, 1200);  // 360 deg / 0.3
  EXPECT_DOUBLE_EQ(fc.no_return_range, 70.0);
}

TEST(ClosedLoopConfig, NonDefaultSettingsReachTheFrontEnd) {
  RuntimeConfig rc;
  rc.vehicle.robot_radius = 0.3;
  rc.frontend.clearance_margin = 0.25;
  rc.frontend.window = 60.0;
  rc.frontend.z_min = 0.5;
  rc.frontend.z_max = 3.0;
  rc.frontend.allocation_max_speed = 12.0;
  rc.frontend.allocation_max_acceleration = 9.0;
  rc.frontend.path_clearance_distance = 0.55;
  rc.frontend.path_clearance_penalty = 3.0;
  rc.frontend.time_allocation = loong::config::TimeAllocation::mlp;
  rc.sensor.lidar = loong::config::LidarKind::uniform;
  rc.frontend.trajectory_reuse = false;
  rc.frontend.waypoints = loong::config::WaypointPlacement::seed_overlap_midpoint;
  const loong::config::SolverShape shape{.horizon = 30, .dt = 0.02, .corridor_last = 7, .rows = 9};
  const auto fc = loong::config::frontend_config(rc, shape, "/w/mlp.bin");
  EXPECT_FALSE(fc.front_end.trajectory_reuse);
  EXPECT_EQ(fc.front_end.waypoint_mode, loong::corridor::WaypointMode::kSeedOverlapMidpoint);
  EXPECT_NEAR(fc.front_end.corridor.robot_radius, 0.3 + 0.05 * std::sqrt(3.0) + 0.25, 1e-12);
  EXPECT_NEAR(fc.map.inflation_radius, 0.55 + 0.15 * std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(fc.map.window_size.x(), 60.0);
  EXPECT_EQ(fc.front_end.horizon_N, 30);
  EXPECT_DOUBLE_EQ(fc.front_end.stage_dt, 0.02);
  EXPECT_EQ(fc.front_end.corridor_G, 7);
  EXPECT_EQ(fc.front_end.corridor.max_faces, 8);
  EXPECT_DOUBLE_EQ(fc.front_end.allocation.max_speed, 12.0);
  EXPECT_DOUBLE_EQ(fc.front_end.allocation.max_acceleration, 9.0);
  EXPECT_EQ(fc.front_end.astar.clearance_voxels, 6);  // 0.55 m, rounded to 0.1 m voxels
  EXPECT_DOUBLE_EQ(fc.front_end.astar.clearance_penalty, 3.0);
  EXPECT_EQ(fc.front_end.time_allocation_weights, "/w/mlp.bin");
  EXPECT_DOUBLE_EQ(fc.z_min, 0.5);
  EXPECT_DOUBLE_EQ(fc.z_max, 3.0);
  ASSERT_TRUE(fc.lidar.has_value());
  EXPECT_EQ(fc.lidar->pattern, loong::sim::LidarPattern::uniform360);
  EXPECT_EQ(fc.lidar->rings, 40);  // the uniform pattern's own defaults
  // The JSON record carries the same numbers.
  const nlohmann::json j = loong::config::frontend_config_json(fc);
  EXPECT_DOUBLE_EQ(j["map"]["window_size"][0].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(j["front_end"]["corridor"]["robot_radius"].get<double>(),
                   fc.front_end.corridor.robot_radius);
  EXPECT_EQ(j["front_end"]["time_allocation_weights"], "/w/mlp.bin");
  EXPECT_EQ(j["lidar"]["pattern"], "uniform360");
  EXPECT_EQ(j["front_end"]["trajectory_reuse"], false);
  EXPECT_EQ(j["front_end"]["waypoint_mode"], "seed_overlap_midpoint");
}

TEST(ClosedLoopConfig, ObservedLimitNeedsALidarAndTheSetting) {
  RuntimeConfig rc;
  const auto shape = loong::config::shape_of(*loong_default_interface());
  rc.sensor.lidar = loong::config::LidarKind::off;
  auto fc = loong::config::frontend_config(rc, shape, "");
  EXPECT_FALSE(fc.limit_to_observed);
  EXPECT_FALSE(fc.lidar.has_value());
  EXPECT_TRUE(loong::config::frontend_config_json(fc)["lidar"].is_null());
  rc.sensor.lidar = loong::config::LidarKind::generic360;
  rc.frontend.observed_limit = false;
  fc = loong::config::frontend_config(rc, shape, "");
  EXPECT_FALSE(fc.limit_to_observed);
  EXPECT_FALSE(fc.lidar.has_value());
}

TEST(ClosedLoopConfig, LidarPatterns) {
  loong::config::SensorSettings s;
  s.resolution_deg = 1.0;
  const auto g = loong::config::lidar_config(s);
  EXPECT_EQ(g.rings, 179);
  EXPECT_EQ(g.columns, 360);
  EXPECT_DOUBLE_EQ(g.elevation_min_deg, -89.0);
  EXPECT_DOUBLE_EQ(g.max_range, 70.0);
  EXPECT_DOUBLE_EQ(g.downsample, 0.1);
  s.lidar = loong::config::LidarKind::mid360;
  EXPECT_EQ(loong::config::lidar_config(s).pattern, loong::sim::LidarPattern::mid360);
  EXPECT_DOUBLE_EQ(loong::config::lidar_config(s).elevation_max_deg, 52.0);
  s.lidar = loong::config::LidarKind::generic360;
  s.resolution_deg = 0.05;
  EXPECT_THROW((void)loong::config::lidar_config(s), std::invalid_argument);
}

TEST(ClosedLoopConfig, MapWindowSpansTheBandAndItsMargins) {
  const auto fc = loong::config::frontend_config(
      RuntimeConfig{}, loong::config::shape_of(*loong_default_interface()), "");
  const auto m = loong::scenario::frontend_map_window(fc);
  // band 2.5 m + 2 x (band margin 0.2 + corridor radius 0.2866 + 0.1 + voxel 0.1)
  EXPECT_NEAR(m.window_size.z(), 2.5 + 2.0 * (0.2 + 0.3 + 0.05 * std::sqrt(3.0) + 0.1), 1e-12);
  EXPECT_DOUBLE_EQ(m.window_size.x(), 90.0);
  EXPECT_DOUBLE_EQ(m.inflation_radius, fc.map.inflation_radius);
  const Eigen::Vector3d c = loong::config::frontend_map_centre(fc, {4.0, -7.0, 1.2});
  EXPECT_DOUBLE_EQ(c.x(), 4.0);
  EXPECT_DOUBLE_EQ(c.y(), -7.0);
  EXPECT_DOUBLE_EQ(c.z(), 2.25);
}

}  // namespace
