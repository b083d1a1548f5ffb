// A world of vertical cylinders (plus an optional ground plane z = 0), the geometry of the
// procedural forest and of the time-critical field. Cylinders are binned in a uniform 2-D grid
// over x, y; a ray walks the grid cells it crosses (2-D DDA) and tests only their cylinders
// analytically, so a ray costs O(cells crossed), not O(cylinders).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/cylinder.hpp"
#include "sim/world.hpp"

namespace loong::sim {

class CylinderWorld final : public World {
 public:
  // `name` is used in describe(). Throws std::invalid_argument for a cylinder with a
  // non-finite or non-positive radius, or z_max < z_min.
  CylinderWorld(std::vector<Cylinder> cylinders, bool ground_plane, std::string name);

  const std::vector<Cylinder>& cylinders() const { return cylinders_; }
  bool has_ground_plane() const { return ground_; }
  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  std::string describe() const override;

 protected:
  std::optional<double> raycast_unchecked(const Eigen::Vector3d& origin,
                                          const Eigen::Vector3d& direction,
                                          double max_range) const override;
  double distance_unchecked(const Eigen::Vector3d& p) const override;

 private:
  const std::vector<std::uint32_t>& cell(int i, int j) const {
    return cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(i)];
  }

  std::vector<Cylinder> cylinders_;
  bool ground_;
  std::string name_;
  Eigen::AlignedBox3d bounds_;
  // Grid over the x, y extent of all cylinders; a cylinder is listed in every cell its
  // bounding square touches.
  Eigen::Vector2d grid_min_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace loong::sim
