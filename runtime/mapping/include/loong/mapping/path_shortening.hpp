#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "loong/mapping/sliding_voxel_map.hpp"

namespace loong::mapping {

// Furthest-visible-point shortening of a grid path: from the current vertex, find a vertex
// further along the path that is in line of sight (exact voxel traversal in the inflated map)
// while the one after it is not (exponential probing, then bisection); keep it and continue
// from it.
// The result is a subsequence of the input with the same endpoints, so by the triangle
// inequality it is never longer; every new segment has been checked free. An input step that
// itself fails the (conservative) line-of-sight test, e.g. an A* diagonal squeezing past a
// blocked corner, is kept as it is.
class PathShortener {
 public:
  // Paths of up to `capacity` vertices are accepted; the output buffer is allocated here.
  explicit PathShortener(std::size_t capacity);

  // Returns the shortened path; it points into this object's buffer and stays valid until the
  // next call. Throws std::invalid_argument when the path is longer than the capacity or holds a
  // non-finite vertex.
  std::span<const Eigen::Vector3d> shorten(const SlidingVoxelMap& map,
                                           std::span<const Eigen::Vector3d> path);

 private:
  std::vector<Eigen::Vector3d> out_;
  std::size_t capacity_;
};

// Sum of the segment lengths of a polyline (0 for fewer than two vertices).
double polylineLength(std::span<const Eigen::Vector3d> path);

}  // namespace loong::mapping
