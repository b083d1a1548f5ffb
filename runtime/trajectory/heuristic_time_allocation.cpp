#include "trajectory/heuristic_time_allocation.hpp"

#include <algorithm>
#include <cmath>

namespace loong::trajectory {

namespace {
// Segments shorter than this are considered coincident waypoints: MINCO would still solve, but
// such a waypoint carries no geometric information and usually signals a front-end bug.
constexpr double kMinSegmentLength = 1e-6;
}  // namespace

double trapezoid_duration(double distance, double max_speed, double max_acceleration) {
  // Accelerating to v_max and braking back needs v_max^2 / a_max of distance.
  if (distance >= max_speed * max_speed / max_acceleration) {
    return distance / max_speed + max_speed / max_acceleration;
  }
  return 2.0 * std::sqrt(distance / max_acceleration);
}

Status heuristic_durations(const Eigen::Ref<const Eigen::Matrix3Xd>& waypoints,
                           const HeuristicAllocationParams& params,
                           Eigen::Ref<Eigen::VectorXd> durations) {
  const int m = static_cast<int>(waypoints.cols()) - 1;
  if (m < 1) return Status::kNoSegments;
  if (durations.size() != m) return Status::kOutOfRange;
  if (!waypoints.allFinite()) return Status::kNonFiniteInput;
  if (!std::isfinite(params.max_speed) || !std::isfinite(params.max_acceleration) ||
      !std::isfinite(params.min_duration) || params.max_speed <= 0.0 ||
      params.max_acceleration <= 0.0 || params.min_duration < 0.0) {
    return Status::kInvalidLimits;
  }
  for (int i = 0; i < m; ++i) {
    const double d = (waypoints.col(i + 1) - waypoints.col(i)).norm();
    if (d < kMinSegmentLength) return Status::kZeroLengthSegment;
    durations[i] = std::max(params.min_duration,
                            trapezoid_duration(d, params.max_speed, params.max_acceleration));
  }
  return Status::kOk;
}

}  // namespace loong::trajectory
