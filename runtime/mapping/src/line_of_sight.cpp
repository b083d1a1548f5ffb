#include "loong/mapping/line_of_sight.hpp"

#include "loong/mapping/voxel_traversal.hpp"

namespace loong::mapping {

bool lineOfSight(const SlidingVoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return traverseVoxels(a, b, map.resolution(),
                        [&map](const Voxel& v) { return map.inWindow(v) && !map.inflated(v); });
}

}  // namespace loong::mapping
