#pragma once
// Crops a point cloud to an axis-aligned box: the local obstacle set of one corridor (until the
// voxel map provides a local query). Reuses `out`'s capacity.
#include <Eigen/Core>

#include <span>
#include <vector>

namespace loong::corridor {

void crop_points(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& lo,
                 const Eigen::Vector3d& hi, std::vector<Eigen::Vector3d>& out);

}  // namespace loong::corridor
