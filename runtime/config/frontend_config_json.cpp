#include "config/frontend_config_json.hpp"

namespace loong::config {
namespace {

nlohmann::json vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json front_end_json(const frontend::FrontEndConfig& c) {
  const corridor::CorridorOptions& co = c.corridor;
  return {{"astar",
           {{"node_budget", c.astar.node_budget},
            {"search_margin", c.astar.search_margin},
            {"relocation_radius", c.astar.relocation_radius},
            {"heuristic_weight", c.astar.heuristic_weight},
            {"clearance_voxels", c.astar.clearance_voxels},
            {"clearance_penalty", c.astar.clearance_penalty},
            {"z_min", c.astar.z_min},
            {"z_max", c.astar.z_max}}},
          {"corridor",
           {{"robot_radius", co.robot_radius},
            {"max_rounds", co.max_rounds},
            {"min_volume_gain", co.min_volume_gain},
            {"seed_radius", co.seed_radius},
            {"max_faces", co.max_faces},
            {"mvie",
             {{"gap_tolerance", co.mvie.gap_tolerance},
              {"centering_tolerance", co.mvie.centering_tolerance},
              {"max_newton_steps", co.mvie.max_newton_steps},
              {"t_growth", co.mvie.t_growth}}}}},
          {"fallback_robot_radius", c.fallback_robot_radius},
          {"corridor_margin", c.corridor_margin},
          {"corridor_margin_z", c.corridor_margin_z},
          {"corridor_reuse", c.corridor_reuse},
          {"waypoint_mode", c.waypoint_mode == corridor::WaypointMode::kChebyshevCenter
                                ? "chebyshev_center"
                                : "seed_overlap_midpoint"},
          {"allocation",
           {{"max_speed", c.allocation.max_speed},
            {"max_acceleration", c.allocation.max_acceleration},
            {"min_duration", c.allocation.min_duration}}},
          {"time_allocation_weights", c.time_allocation_weights},
          {"limits",
           {{"min_thrust", c.limits.min_thrust},
            {"max_thrust", c.limits.max_thrust},
            {"max_body_rate", vec3(c.limits.max_body_rate)},
            {"yaw_mode", c.limits.yaw_mode == trajectory::YawMode::kHeld ? "held" : "free"}}},
          {"mlp_max_violation", c.mlp_max_violation},
          {"mlp_check_samples", c.mlp_check_samples},
          {"max_segments", c.max_segments},
          {"trajectory_reuse", c.trajectory_reuse},
          {"horizon_N", c.horizon_N},
          {"corridor_G", c.corridor_G},
          {"stage_dt", c.stage_dt},
          {"braking_box_half_width", c.braking_box_half_width}};
}

nlohmann::json lidar_json(const sim::LidarConfig& l) {
  return {{"pattern", l.pattern == sim::LidarPattern::mid360 ? "mid360" : "uniform360"},
          {"frame_rate", l.frame_rate},
          {"points_per_second", l.points_per_second},
          {"elevation_min_deg", l.elevation_min_deg},
          {"elevation_max_deg", l.elevation_max_deg},
          {"rings", l.rings},
          {"columns", l.columns},
          {"min_range", l.min_range},
          {"max_range", l.max_range},
          {"downsample", l.downsample}};
}

}  // namespace

nlohmann::json frontend_config_json(const scenario::FrontEndReferenceConfig& c) {
  return {{"front_end", front_end_json(c.front_end)},
          {"map",
           {{"resolution", c.map.resolution},
            {"window_size", vec3(c.map.window_size)},
            {"inflation_radius", c.map.inflation_radius},
            {"keep_first_point", c.map.keep_first_point}}},
          {"goal_tolerance", c.goal_tolerance},
          {"z_min", c.z_min},
          {"z_max", c.z_max},
          {"band_margin", c.band_margin},
          {"limit_to_observed", c.limit_to_observed},
          {"path_visibility", c.path_visibility},
          {"mapping_thread", c.mapping_thread},
          {"observed_cell", c.observed_cell},
          {"observed_stride", c.observed_stride},
          {"observed_margin", c.observed_margin},
          {"observed_extent", c.observed_extent},
          {"lidar", c.lidar ? lidar_json(*c.lidar) : nlohmann::json(nullptr)},
          {"minco_path", c.minco_path},
          {"no_return_range", c.no_return_range},
          {"no_return_stride", c.no_return_stride},
          {"observed_rays_per_frame", c.observed_rays_per_frame},
          {"observed_spread_cycles", c.observed_spread_cycles}};
}

}  // namespace loong::config
