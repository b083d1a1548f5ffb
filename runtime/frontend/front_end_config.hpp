// Configuration of the planning front end; defaults follow the paper (N = 20, G = 10,
// dt = 0.03 s) and the module authors' recommendations (A* weight 1.5, ~20k node budget).
#pragma once

#include <string>
#include "corridor/ciri.hpp"
#include "corridor/overlap_waypoint.hpp"
#include "loong/mapping/astar_planner.hpp"

#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/sampled_limits.hpp"

namespace loong::frontend {

struct FrontEndConfig {
  mapping::AStarConfig astar{.node_budget = 20000,
                             .search_margin = 3.0,
                             .relocation_radius = 0.6,
                             .heuristic_weight = 1.5};
  // Corridors use the raw points of the map; the map's inflation radius should be at least
  // robot_radius + resolution * sqrt(3) so that segments between free voxel centres keep r
  // clearance to raw points (each raw point is up to resolution*sqrt(3)/2 from its voxel centre).
  corridor::CorridorOptions corridor;
  // When the first path segment (from the vehicle) gets no corridor at corridor.robot_radius,
  // one more try at this radius (0: none). The corridor radius carries a clearance margin
  // beyond the robot; a vehicle that has come closer than the margin to an obstacle still needs
  // a corridor from where it is, or the planner holds a stale plan (SUPER map: every collision
  // came after "corridor failed"). The margin yields before the robot radius does.
  double fallback_robot_radius = 0.0;
  // Crop/bounding box = seed bounding box +- margin horizontally, +- corridor_margin_z
  // vertically [m]. The smaller vertical margin keeps the ground (most of a forest map's points)
  // out of the crop when flying a metre or more above it: 3x fewer points per CIRI call on the
  // SUPER map; the corridor is bounded by the box faces either way.
  double corridor_margin = 2.5;
  double corridor_margin_z = 1.0;
  // Reuse a corridor of the previous plan when it contains the new seed and is re-certified on
  // the current map points of its own crop box (the same guarantee as a fresh build).
  bool corridor_reuse = true;
  corridor::WaypointMode waypoint_mode = corridor::WaypointMode::kChebyshevCenter;
  trajectory::HeuristicAllocationParams allocation;
  // Learned time allocation: weights file of the MLP (runtime/trajectory/weights/); empty = the
  // heuristic only. Its durations are used when the MINCO through them exceeds no limit by more
  // than mlp_max_violation (fraction of the limit, at mlp_check_samples per segment), else the
  // heuristic is the fallback. `limits` has yaw free, as the MPCC flies the reference; the MLP
  // was trained on the stricter yaw-held-at-0 reading (runtime/trajectory/README.md).
  std::string time_allocation_weights;
  trajectory::DynamicLimits limits = trajectory::yaw_free_limits();
  double mlp_max_violation = 0.10;
  int mlp_check_samples = 8;
  // Planning horizon in path segments: a longer shortened path is cut after this many.
  int max_segments = 12;
  bool trajectory_reuse = true;
  int horizon_N = 20;      // MPCC stages: N+1 reference samples
  int corridor_G = 10;     // stages 1..G carry the local corridor
  double stage_dt = 0.03;  // [s]
  // Half-width of the box used as local corridor when no CIRI corridor can be built [m].
  double braking_box_half_width = 0.3;
};

// Throws std::invalid_argument naming the offending field.
void validate(const FrontEndConfig& config);

}  // namespace loong::frontend
