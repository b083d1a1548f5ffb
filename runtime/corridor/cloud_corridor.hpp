#pragma once
// The corridor of one seed segment on a raw point cloud, as `loong corridor` builds it: the
// crop box [min(a, b) - margin, max(a, b) + margin] bounds the polytope, and every cloud point
// within that box grown by the robot radius is passed to the builder -- a point just outside
// the box can be closer than r to a box face, so cropping to the box alone would leave it
// uncertified. The certificate then holds for every point of the cloud.
#include <Eigen/Core>

#include <span>
#include <vector>

#include "corridor/ciri.hpp"

namespace loong::corridor {

// `local` receives the points given to the builder (reused capacity).
CorridorStatus build_cloud_corridor(CorridorBuilder& builder,
                                    std::span<const Eigen::Vector3d> cloud,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    double margin, const CorridorOptions& options, Corridor& out,
                                    std::vector<Eigen::Vector3d>& local);

}  // namespace loong::corridor
