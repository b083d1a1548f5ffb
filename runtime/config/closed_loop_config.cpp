#include "config/closed_loop_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::config {

SolverShape shape_of(const loong_solver_interface& solver) {
  return {.horizon = solver.n,
          .dt = solver.dt,
          .corridor_last = solver.corridor_last,
          .rows = solver.ng};
}

// The generator's mapping (generator/solver/solver_codegen.cpp, ocp/quadrotor_mpcc.cpp): n =
// horizon, dt, corridor_last = corridor_stages, ng = corridor_rows.
SolverShape shape_of(const airframe::Airframe& airframe) {
  const airframe::MpccSettings& m = airframe.mpcc;
  return {.horizon = m.horizon,
          .dt = m.dt,
          .corridor_last = m.corridor_stages,
          .rows = m.corridor_rows};
}

sim::LidarConfig lidar_config(const SensorSettings& sensor) {
  sim::LidarConfig lc;
  if (sensor.lidar == LidarKind::uniform) {
    lc.pattern = sim::LidarPattern::uniform360;
  } else if (sensor.lidar == LidarKind::generic360) {
    const double res = sensor.resolution_deg;
    if (!(res >= 0.1 && res <= 10.0))
      throw std::invalid_argument("sensor.resolution_deg must be in [0.1, 10] deg, got " +
                                  std::to_string(res));
    lc.pattern = sim::LidarPattern::uniform360;
    lc.elevation_min_deg = -89.0;
    lc.elevation_max_deg = 89.0;
    lc.rings = static_cast<int>(std::lround(178.0 / res)) + 1;
    lc.columns = static_cast<int>(std::lround(360.0 / res));
    lc.min_range = 0.1;
    lc.max_range = 70.0;
    lc.downsample = 0.1;
  }
  return lc;
}

scenario::FrontEndReferenceConfig frontend_config(const RuntimeConfig& config,
                                                  const SolverShape& solver,
                                                  const std::string& mlp_weights) {
  // frontend_reference_config reads only these four fields of the interface.
  loong_solver_interface shape{};
  shape.n = solver.horizon;
  shape.dt = solver.dt;
  shape.corridor_last = solver.corridor_last;
  shape.ng = solver.rows;
  const FrontEndSettings& f = config.frontend;
  scenario::FrontEndReferenceConfig fc = scenario::frontend_reference_config(
      shape, config.vehicle.robot_radius, f.clearance_margin, f.window);
  fc.z_min = f.z_min;
  fc.z_max = f.z_max;
  // A* keeps to the band (as FrontEndReference sets it): `loong plan` builds its FrontEnd from
  // fc.front_end directly.
  fc.front_end.astar.z_min = f.z_min;
  fc.front_end.astar.z_max = f.z_max;
  fc.front_end.allocation.max_speed = f.allocation_max_speed;
  fc.front_end.allocation.max_acceleration = f.allocation_max_acceleration;
  fc.front_end.astar.clearance_voxels =
      static_cast<int>(std::lround(f.path_clearance_distance / fc.map.resolution));
  fc.front_end.astar.clearance_penalty = f.path_clearance_penalty;
  fc.front_end.astar.node_budget = static_cast<std::size_t>(f.search_nodes);
  fc.front_end.trajectory_reuse = f.trajectory_reuse;
  fc.front_end.waypoint_mode = f.waypoints == WaypointPlacement::seed_overlap_midpoint
                                   ? corridor::WaypointMode::kSeedOverlapMidpoint
                                   : corridor::WaypointMode::kChebyshevCenter;
  if (f.time_allocation == TimeAllocation::mlp) fc.front_end.time_allocation_weights = mlp_weights;
  // The path the MPCC may use ends before space no LiDAR ray has crossed (observed_space.hpp);
  // the frames' ray pattern comes from the same LiDAR model as the runner's.
  fc.limit_to_observed = config.sensor.lidar != LidarKind::off && f.observed_limit;
  fc.path_visibility = f.path_visibility;
  fc.mapping_thread = f.mapping_thread;
  fc.map.keep_first_point = f.map_keep_first;
  if (fc.limit_to_observed) {
    fc.lidar = lidar_config(config.sensor);
    // A ray without a return saw free space up to the sensor's range: the plan reaches 45 m.
    fc.no_return_range = fc.lidar->max_range;
  }
  return fc;
}

Eigen::Vector3d frontend_map_centre(const scenario::FrontEndReferenceConfig& config,
                                    const Eigen::Vector3d& vehicle) {
  return {vehicle.x(), vehicle.y(), 0.5 * (config.z_min + config.z_max)};
}

}  // namespace loong::config
