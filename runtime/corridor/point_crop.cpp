#include "corridor/point_crop.hpp"

namespace loong::corridor {

void crop_points(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& lo,
                 const Eigen::Vector3d& hi, std::vector<Eigen::Vector3d>& out) {
  out.clear();
  for (const Eigen::Vector3d& p : points)
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) out.push_back(p);
}

}  // namespace loong::corridor
