#include "loong/mapping/path_shortening.hpp"

#include <stdexcept>
#include <string>

#include "loong/mapping/line_of_sight.hpp"

namespace loong::mapping {

PathShortener::PathShortener(std::size_t capacity) : capacity_(capacity) {
  out_.reserve(capacity);
}

std::span<const Eigen::Vector3d> PathShortener::shorten(const SlidingVoxelMap& map,
                                                        std::span<const Eigen::Vector3d> path) {
  if (path.size() > capacity_) {
    throw std::invalid_argument("PathShortener::shorten: path has " + std::to_string(path.size()) +
                                " vertices, capacity is " + std::to_string(capacity_));
  }
  for (const Eigen::Vector3d& p : path) {
    if (!p.allFinite()) {
      throw std::invalid_argument("PathShortener::shorten: path has a non-finite vertex");
    }
  }
  out_.clear();
  if (path.empty()) return {};
  out_.push_back(path.front());
  std::size_t i = 0;
  const std::size_t last = path.size() - 1;
  while (i < last) {
    // Always advance at least one vertex, then as far as the line of sight reaches. Stopping at
    // the first invisible vertex keeps the cost linear in the path length for typical paths.
    std::size_t j = i + 1;
    while (j < last && lineOfSight(map, path[i], path[j + 1])) ++j;
    out_.push_back(path[j]);
    i = j;
  }
  return std::span<const Eigen::Vector3d>(out_.data(), out_.size());
}

double polylineLength(std::span<const Eigen::Vector3d> path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

}  // namespace loong::mapping
