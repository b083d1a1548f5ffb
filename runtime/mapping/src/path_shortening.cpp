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
    // Always advance at least one vertex, then as far as the line of sight reaches: probe
    // vertices i+2, i+4, i+8, ... until one is hidden (or the end is seen), then bisect between
    // the last visible and the first hidden probe. O(log n) sight lines per kept vertex instead
    // of one per skipped vertex (each costs its length in voxels: quadratic on long straight
    // runs). The kept vertex j is visible from i and j+1 is not (or j is the end).
    std::size_t visible = i + 1, hidden = last + 1;
    for (std::size_t step = 2;; step *= 2) {
      const std::size_t k = std::min(i + step, last);
      if (!lineOfSight(map, path[i], path[k])) {
        hidden = k;
        break;
      }
      visible = k;
      if (k == last) break;
    }
    while (hidden - visible > 1) {
      const std::size_t mid = visible + (hidden - visible) / 2;
      if (lineOfSight(map, path[i], path[mid])) {
        visible = mid;
      } else {
        hidden = mid;
      }
    }
    out_.push_back(path[visible]);
    i = visible;
  }
  return std::span<const Eigen::Vector3d>(out_.data(), out_.size());
}

double polylineLength(std::span<const Eigen::Vector3d> path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

}  // namespace loong::mapping
