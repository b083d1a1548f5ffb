// The geometric input of a time allocation: waypoints and boundary derivatives. Offline tools
// (feasible scaling, Ipopt min-time reference) take it by value; the 100 Hz path uses MincoS3
// directly.
#pragma once

#include <Eigen/Core>

namespace loong::trajectory {

struct WaypointProblem {
  Eigen::Matrix3Xd waypoints;  // 3 x (M+1), first/last column are start/end positions
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d vf = Eigen::Vector3d::Zero();
  Eigen::Vector3d af = Eigen::Vector3d::Zero();

  int num_segments() const { return static_cast<int>(waypoints.cols()) - 1; }
};

}  // namespace loong::trajectory
