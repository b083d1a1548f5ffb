// The simulator's ground truth about obstacles: what a LiDAR ray hits and how far the robot is
// from the nearest obstacle (collision truth). Implementations: EmptyWorld, CylinderWorld
// (procedural forest and the time-critical field), PointCloudWorld (voxelised PCD maps).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace loong::sim {

class World {
 public:
  virtual ~World() = default;

  // Distance t in [0, max_range] of the first obstacle surface along origin + t * direction,
  // or nullopt if the ray reaches max_range without a hit. `direction` must be a unit vector
  // (checked to 1e-6); a ray starting inside an obstacle hits at t = 0. Throws
  // std::invalid_argument on non-finite input, a non-unit direction or a negative range.
  std::optional<double> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_range) const;

  // Euclidean distance from p to the nearest obstacle point (0 inside an obstacle),
  // +infinity if the world has no obstacle. Throws std::invalid_argument on non-finite p.
  double distance(const Eigen::Vector3d& p) const;

  // Collision truth for a spherical robot of the given radius centred at p.
  bool collides(const Eigen::Vector3d& p, double robot_radius) const {
    return distance(p) <= robot_radius;
  }

  // Axis-aligned box holding every obstacle (an infinite ground plane is not counted in x, y);
  // empty (isEmpty()) for a world without obstacles.
  virtual Eigen::AlignedBox3d bounds() const = 0;

  // One line for logs and reports, e.g. "forest: 412 cylinders, 50 x 50 m".
  virtual std::string describe() const = 0;

 protected:
  // Called with validated arguments only.
  virtual std::optional<double> raycast_unchecked(const Eigen::Vector3d& origin,
                                                  const Eigen::Vector3d& direction,
                                                  double max_range) const = 0;
  virtual double distance_unchecked(const Eigen::Vector3d& p) const = 0;
};

// No obstacles at all: rays never hit, the distance is infinite.
class EmptyWorld final : public World {
 public:
  Eigen::AlignedBox3d bounds() const override { return Eigen::AlignedBox3d(); }
  std::string describe() const override { return "empty"; }

 protected:
  std::optional<double> raycast_unchecked(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                          double) const override {
    return std::nullopt;
  }
  double distance_unchecked(const Eigen::Vector3d&) const override;
};

}  // namespace loong::sim
