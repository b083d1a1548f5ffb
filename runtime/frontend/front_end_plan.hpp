// One plan of the front end: everything the MPCC and the reports need, preallocated.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "corridor/ciri.hpp"
#include "trajectory/arc_length_table.hpp"
#include "trajectory/piecewise_quintic.hpp"

namespace loong::frontend {

struct FrontEndPlan {
  // path_capacity: longest A* path (the node budget).
  FrontEndPlan(int max_segments, int horizon_N, std::size_t path_capacity);
  // Non-copyable: the arc-length table points at this object's own curve.
  FrontEndPlan(const FrontEndPlan&) = delete;
  FrontEndPlan& operator=(const FrontEndPlan&) = delete;

  bool braking = false;                           // a braking reference (no usable path)
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();  // position the plan starts at
  Eigen::Vector3d p_G = Eigen::Vector3d::Zero();  // end of the local-corridor seed
  std::vector<Eigen::Vector3d> astar_path;        // A* voxel centres
  std::vector<Eigen::Vector3d> path;              // p_c + shortened path (truncated to horizon)
  int num_segments = 0;                           // corridors = MINCO segments
  std::vector<corridor::Corridor> corridors;      // corridor i contains path[i] -> path[i+1]
  // Bounding box of the points each corridor is certified against (its crop box), so a later
  // cycle can re-certify it on the current map and reuse it.
  std::vector<Eigen::AlignedBox3d> corridor_boxes;
  // Map change stamp (SlidingVoxelMap::changeStamp) at which each corridor was last certified
  // on the points of its box: while the map reports no change in the box, it needs no re-check.
  std::vector<std::uint32_t> corridor_stamps;
  int reused_corridors = 0;    // path + local corridors taken over from the previous plan
  Eigen::Matrix3Xd waypoints;  // columns 0..num_segments: p_c, overlap waypoints, path end
  Eigen::VectorXd durations;   // entries 0..num_segments-1
  int waypoint_fallbacks = 0;  // overlaps where the shared seed vertex was used instead
  trajectory::PiecewiseQuintic trajectory;
  trajectory::ArcLengthTable arc_length;
  std::vector<trajectory::PathSample> stages;  // N+1 samples (p_d, unit tangent) per stage
  corridor::Corridor local_corridor;           // stages 1..G, seed p_c -> p_G
  Eigen::AlignedBox3d local_corridor_box;
  std::uint32_t local_corridor_stamp = 0;
  corridor::CorridorStatus local_corridor_status = corridor::CorridorStatus::kInvalidInput;
};

}  // namespace loong::frontend
