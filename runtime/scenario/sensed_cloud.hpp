// What the planner side knows of the world: every LiDAR return so far, de-duplicated to one
// point per voxel (a 100 m flight sees the same surfaces in dozens of frames) and binned in
// coarse cells so that "points near the path ahead" is a local query, not a scan of the map.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace loong::scenario {

class SensedCloud {
 public:
  // voxel: de-duplication size [m]; cell: bin size of the box query [m]. Throws
  // std::invalid_argument unless 0 < voxel <= cell.
  explicit SensedCloud(double voxel = 0.1, double cell = 2.0);

  // Adds the points of one frame; returns how many were new voxels. Non-finite points are
  // skipped (a sensor never returns them, but the interface must not store NaN).
  std::size_t insert(std::span<const Eigen::Vector3d> points);
  void clear();

  // Every stored point of the axis-aligned box [lo, hi] appended to `out` (cleared first).
  void query_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 std::vector<Eigen::Vector3d>& out) const;

  std::size_t size() const { return points_.size(); }
  // All points in insertion order.
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

 private:
  static std::uint64_t key(const Eigen::Vector3d& p, double size);
  double voxel_, cell_;
  std::unordered_set<std::uint64_t> voxels_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace loong::scenario
