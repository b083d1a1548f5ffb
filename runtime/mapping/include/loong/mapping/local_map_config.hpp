#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace loong::mapping {

// Geometry of the sliding local map. The defaults match the paper's use: 0.1 m voxels in a
// 40 x 40 x 6 m window centred on the vehicle, obstacles inflated by a 0.2 m robot radius.
struct LocalMapConfig {
  double resolution = 0.1;                       // voxel edge length [m]
  Eigen::Vector3d window_size{40.0, 40.0, 6.0};  // extent of the window [m], rounded to voxels
  // A voxel is "inflated" (blocked for search) when its centre lies within this distance of the
  // centre of an occupied voxel. Usually the robot radius; 0 inflates nothing.
  double inflation_radius = 0.2;
  // Which return a voxel keeps as its point: the first one (the default: a voxel's point then
  // never moves, so a certificate computed from a box's points stays valid until a voxel of the
  // box becomes occupied), or the latest one (the point wanders over the voxel's surface as the
  // viewpoint moves, and every LiDAR frame invalidates the certificates of most corridors near
  // an obstacle: the front end re-builds them all in one cycle). Both are returns inside the
  // voxel; the corridor radius covers a voxel either way.
  bool keep_first_point = true;
  // Points SlidingVoxelMap::stage() can hold for insertStaged() (memory reserved up front, 24 B
  // each); 0 = no staging (stage() inserts at once).
  std::size_t staging_capacity = 0;
};

// Throws std::invalid_argument naming the offending field when the config is unusable
// (non-finite or non-positive sizes, a window too large for 32-bit cell indices, an inflation
// radius so large that the per-voxel inflation counter could overflow).
void validate(const LocalMapConfig& config);

}  // namespace loong::mapping
