// Collision truth between control ticks. At 30 m/s the robot moves 0.3 m per 10 ms tick, more
// than a 0.1 m voxel wall is thick, so checking only the tick end points could fly through thin
// obstacles. The world distance is 1-Lipschitz: on a segment of length L whose end points have
// clearances da and db, every point has clearance >= (da + db - L) / 2. Segments whose bound
// exceeds the robot radius are certified free; the others are bisected (down to 1 mm) and their
// mid points queried. The motion within one tick is taken as the straight segment between the
// sampled positions (the path's curvature over 10 ms is far below the radius).
#pragma once

#include <Eigen/Core>

#include "sim/world.hpp"

namespace loong::scenario {

struct SweepResult {
  bool collision = false;
  double fraction = 1.0;       // position along a -> b of a contact (1: none)
  double min_clearance = 0.0;  // smallest clearance queried (end points included)
};

// da, db: world.distance(a), world.distance(b) (the caller has them already).
SweepResult swept_collision(const sim::World& world, const Eigen::Vector3d& a, double da,
                            const Eigen::Vector3d& b, double db, double robot_radius);

}  // namespace loong::scenario
