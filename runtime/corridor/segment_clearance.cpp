#include "corridor/segment_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace loong::corridor {

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

double segment_clearance(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points)
    best = std::min(best, (p - closest_on_segment(a, b, p)).squaredNorm());
  return std::sqrt(best);
}

}  // namespace loong::corridor
