#include "scenario/failure_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace loong::scenario {

const char* to_string(FailureCause c) {
  switch (c) {
    case FailureCause::kGround:
      return "ground";
    case FailureCause::kObstacle:
      return "obstacle";
    case FailureCause::kUnobservedObstacle:
      return "unobserved_obstacle";
    case FailureCause::kSolverFallback:
      return "solver_fallback";
    case FailureCause::kTimeLimit:
      return "time_limit";
    case FailureCause::kPlantFailure:
      return "plant_failure";
  }
  return "unknown";
}

double tilt_deg(double w, double x, double y, double z) {
  const double n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > 0.0)) return 0.0;
  // R(2,2) of the normalised quaternion: the world z component of the body z axis.
  const double c = std::clamp(1.0 - 2.0 * (x * x + y * y) / n2, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

double nearest_sensed_distance(const SensedCloud& sensed, const Eigen::Vector3d& p, double radius) {
  std::vector<Eigen::Vector3d> near;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
  sensed.query_box(p - r, p + r, near);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& q : near) best = std::min(best, (q - p).norm());
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

std::optional<Eigen::Vector3d> nearest_world_point(const sim::World& world,
                                                   const Eigen::Vector3d& p) {
  const double d = world.distance(p);
  if (!std::isfinite(d)) return std::nullopt;
  constexpr double h = 0.01;
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
    g[i] = (world.distance(p + e) - world.distance(p - e)) / (2.0 * h);
  }
  if (!(g.norm() >= 0.5)) return std::nullopt;
  return Eigen::Vector3d(p - d * g.normalized());
}

FailureCause classify_collision(const Eigen::Vector3d& contact, double robot_radius,
                                const SensedCloud& sensed, const FailureConfig& config) {
  if (contact.z() - config.ground_z <= robot_radius + config.ground_band)
    return FailureCause::kGround;
  const double d = nearest_sensed_distance(sensed, contact, robot_radius + config.sensed_margin);
  return std::isfinite(d) ? FailureCause::kObstacle : FailureCause::kUnobservedObstacle;
}

std::optional<TrialFailure> analyse_failure(const TrialLog& log, double robot_radius,
                                            const SensedCloud& sensed, const FailureConfig& config,
                                            const sim::World* world) {
  if (log.outcome == TrialOutcome::kGoal) return std::nullopt;
  TrialFailure f;
  f.time = log.end_time;
  f.position = log.end_position;
  if (!log.samples.empty()) {
    f.speed = log.samples.back().velocity.norm();
    f.tilt_deg = log.samples.back().tilt_deg;
  }
  f.last_solver_status = log.last_solver_status;
  f.last_frontend_status = log.last_frontend_status;
  f.nearest_sensed =
      nearest_sensed_distance(sensed, f.position, robot_radius + config.sensed_margin + 2.0);
  switch (log.outcome) {
    case TrialOutcome::kCollision:
      f.cause = classify_collision(f.position, robot_radius, sensed, config);
      if (world) f.obstacle_point = nearest_world_point(*world, f.position);
      break;
    case TrialOutcome::kSolverFailure:
      f.cause = FailureCause::kSolverFallback;
      break;
    case TrialOutcome::kPlantFailure:
      f.cause = FailureCause::kPlantFailure;
      break;
    case TrialOutcome::kTimeLimit:
    case TrialOutcome::kGoal:
      f.cause = FailureCause::kTimeLimit;
      break;
  }
  return f;
}

}  // namespace loong::scenario
