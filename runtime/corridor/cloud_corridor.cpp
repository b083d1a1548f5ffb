#include "corridor/cloud_corridor.hpp"

#include "corridor/point_crop.hpp"

#include <cmath>

namespace loong::corridor {

CorridorStatus build_cloud_corridor(CorridorBuilder& builder,
                                    std::span<const Eigen::Vector3d> cloud,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    double margin, const CorridorOptions& options, Corridor& out,
                                    std::vector<Eigen::Vector3d>& local) {
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - margin;
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + margin;
  // The builder separates a point once its excess is r within 1e-12 (round-off of b = a^T o - r):
  // 1e-9 more radius makes every point of the cloud at least r away, not r - 1e-12.
  CorridorOptions opt = options;
  if (std::isfinite(opt.robot_radius) && opt.robot_radius >= 0.0) opt.robot_radius += 1e-9;
  const double r =
      std::isfinite(opt.robot_radius) && opt.robot_radius > 0.0 ? opt.robot_radius : 0.0;
  crop_points(cloud, lo.array() - r, hi.array() + r, local);
  return builder.build(a, b, local, lo, hi, opt, out);
}

}  // namespace loong::corridor
