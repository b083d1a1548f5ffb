#include "corridor/mission_seeds.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "corridor/point_crop.hpp"
#include "corridor/segment_clearance.hpp"

namespace loong::corridor {

std::vector<Seed> mission_seeds(std::span<const Eigen::Vector3d> points,
                                const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                const MissionSeedOptions& o) {
  std::vector<Seed> seeds;
  const Eigen::Vector3d dir = goal - start;
  const double length = dir.norm();
  if (!(length > 0.0) || !(o.step > 0.0) || !(o.lateral_step > 0.0)) return seeds;
  const Eigen::Vector3d along = dir / length;
  // Horizontal direction across the mission (falls back to x for a vertical mission).
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(along);
  across = across.norm() > 1e-9 ? across.normalized() : Eigen::Vector3d::UnitX();

  const int steps = static_cast<int>(std::ceil(length / o.step));
  const int nl = static_cast<int>(std::floor(o.lateral_range / o.lateral_step));
  const int nv = static_cast<int>(std::floor(o.vertical_range / o.lateral_step));
  std::vector<Eigen::Vector3d> local;
  Eigen::Vector3d prev = start;
  bool prev_valid = true;
  for (int s = 1; s <= steps; ++s) {
    const Eigen::Vector3d centre = start + along * std::min(length, s * o.step);
    // Only points within 2 * min_clearance of some candidate segment can change the score: crop
    // to the box spanned by the start and all candidate ends (the last step's end, the goal, is
    // the centre), grown by that much.
    const Eigen::Vector3d spread =
        (across * o.lateral_range).cwiseAbs() + Eigen::Vector3d(0, 0, o.vertical_range);
    const Eigen::Vector3d lo = prev.cwiseMin(centre - spread).array() - 2.0 * o.min_clearance;
    const Eigen::Vector3d hi = prev.cwiseMax(centre + spread).array() + 2.0 * o.min_clearance;
    crop_points(points, lo, hi, local);
    Eigen::Vector3d best_end = centre;
    double best = -1.0;
    for (int i = -nl; i <= nl; ++i) {
      for (int j = -nv; j <= nv; ++j) {
        const Eigen::Vector3d end =
            (s == steps) ? goal
                         : Eigen::Vector3d(centre + across * i * o.lateral_step +
                                           Eigen::Vector3d::UnitZ() * j * o.lateral_step);
        const double c = segment_clearance(local, prev, end);
        // Prefer clearance, then small offsets (stay near the mission line).
        const double score = std::min(c, 2.0 * o.min_clearance) - 1e-3 * (end - centre).norm();
        if (score > best) {
          best = score;
          best_end = end;
        }
        if (s == steps) break;
      }
      if (s == steps) break;
    }
    if (segment_clearance(local, prev, best_end) >= o.min_clearance) {
      seeds.push_back({prev, best_end, prev_valid && !seeds.empty()});
      prev_valid = true;
    } else {
      prev_valid = false;
    }
    prev = best_end;
  }
  return seeds;
}

}  // namespace loong::corridor
