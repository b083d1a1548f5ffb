#include "sim/world.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace loong::sim {

std::optional<double> World::raycast(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double max_range) const {
  if (!origin.allFinite()) throw std::invalid_argument("World::raycast: origin is not finite");
  if (!direction.allFinite() || std::abs(direction.norm() - 1.0) > 1e-6)
    throw std::invalid_argument("World::raycast: direction must be a finite unit vector");
  if (!(max_range >= 0.0) || !std::isfinite(max_range))
    throw std::invalid_argument("World::raycast: max_range must be finite and >= 0");
  return raycast_unchecked(origin, direction, max_range);
}

double World::distance(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) throw std::invalid_argument("World::distance: point is not finite");
  return distance_unchecked(p);
}

double EmptyWorld::distance_unchecked(const Eigen::Vector3d&) const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace loong::sim
