#pragma once

#include <Eigen/Core>

#include "loong/mapping/sliding_voxel_map.hpp"

namespace loong::mapping {

// True when the straight segment a -> b crosses only free (non-inflated) voxels of the window
// (exact voxel traversal, see voxel_traversal.hpp). Leaving the window counts as blocked, so a
// visible segment is always fully inside the known local map. False for non-finite input.
bool lineOfSight(const SlidingVoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace loong::mapping
