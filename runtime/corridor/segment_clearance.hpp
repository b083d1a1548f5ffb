#pragma once
// Distance from a segment to the nearest point of a cloud: used to pick r-clear seeds and to
// report how much room a seed has.
#include <Eigen/Core>

#include <span>

namespace loong::corridor {

// Closest point of segment a-b to p.
Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p);

// min_k dist(points[k], segment a-b); +inf for an empty cloud.
double segment_clearance(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);

}  // namespace loong::corridor
