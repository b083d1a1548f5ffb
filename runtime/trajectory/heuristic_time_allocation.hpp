// Heuristic time allocation: each segment gets the duration of a trapezoidal (or, if too short
// to reach v_max, triangular) rest-to-rest speed profile over its straight-line length, with a
// minimum-duration floor. Cheap and always defined; used as the initial guess of the min-time
// optimiser and as the fallback when the learned allocator is not available.
#pragma once

#include <Eigen/Core>

#include "trajectory/status.hpp"

namespace loong::trajectory {

struct HeuristicAllocationParams {
  double max_speed = 5.0;          // v_max [m/s]
  double max_acceleration = 10.0;  // a_max [m/s^2]
  double min_duration = 0.05;      // floor per segment [s]
};

// waypoints: 3 x (M+1); durations: resized to M by the caller (size must equal M).
Status heuristic_durations(const Eigen::Ref<const Eigen::Matrix3Xd>& waypoints,
                           const HeuristicAllocationParams& params,
                           Eigen::Ref<Eigen::VectorXd> durations);

// Duration of the trapezoidal profile over a distance (exposed for tests).
double trapezoid_duration(double distance, double max_speed, double max_acceleration);

}  // namespace loong::trajectory
