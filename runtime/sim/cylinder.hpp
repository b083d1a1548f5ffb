// A vertical solid cylinder standing on the ground: the obstacle of the procedural worlds.
// Exact ray intersection (side and both caps) and exact point distance.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace loong::sim {

struct Cylinder {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // axis position in x, y
  double radius = 0.0;
  double z_min = 0.0;  // bottom cap
  double z_max = 0.0;  // top cap
};

// Smallest t >= 0 with origin + t * direction in the closed solid; 0 if the origin is inside.
// `direction` need not be unit; t is in units of its length.
std::optional<double> intersect_ray(const Cylinder& c, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction);

// Euclidean distance from p to the solid (0 inside).
double distance_to(const Cylinder& c, const Eigen::Vector3d& p);

}  // namespace loong::sim
