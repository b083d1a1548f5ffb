// Why a trial failed, from the runner's own records (world truth, the sensed points, the
// controller's last diagnostics). A failed trial gets one cause:
//
//   ground               a collision whose contact centre is at most robot_radius + ground_band
//                        above the ground height ground_z (default 0.2 + 0.15 m above z = 0): the
//                        robot sphere reached the ground, whatever else is near;
//   obstacle             any other collision where some sensed point (every LiDAR return so far)
//                        lies within robot_radius + sensed_margin (0.2 + 0.3 m) of the contact
//                        centre: the planner had seen what it hit;
//   unobserved_obstacle  any other collision: no sensed point that near (never seen);
//   solver_fallback      the controller failed, fell back too long, or sent a rejected command;
//   time_limit, plant_failure  the outcomes of the same names.
//
// The rule checks the ground first: the SUPER map's ground is sensed far ahead (sparsely), so
// "sensed" says little about it, and a height test is exact on the flat ground of every world.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "scenario/sensed_cloud.hpp"
#include "scenario/trial_log.hpp"
#include "sim/world.hpp"

namespace loong::scenario {

struct FailureConfig {
  double ground_z = 0.0;       // m, height of the ground plane
  double ground_band = 0.15;   // m, above robot_radius: a contact this low is the ground
  double sensed_margin = 0.3;  // m, above robot_radius: a sensed point this near was the obstacle
};

enum class FailureCause {
  kGround,
  kObstacle,
  kUnobservedObstacle,
  kSolverFallback,
  kTimeLimit,
  kPlantFailure,
};

const char* to_string(FailureCause c);

struct TrialFailure {
  FailureCause cause = FailureCause::kTimeLimit;
  double time = 0.0;                                   // s, when the outcome was decided
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // contact centre / last position
  double speed = 0.0;                                  // m/s, at the last sample
  double tilt_deg = 0.0;                               // deg, at the last sample
  std::string last_solver_status, last_frontend_status;
  // m, distance from `position` to the nearest sensed point (+inf: none within the search box
  // of robot_radius + sensed_margin + 2 m).
  double nearest_sensed = 0.0;
  // Collisions: the world point touched, estimated as contact - d * grad d of the world distance
  // d (central differences, 1 cm); nullopt for other endings or where the gradient is undefined.
  std::optional<Eigen::Vector3d> obstacle_point;
};

// Angle between the body z axis and the world z axis [deg] for the unit quaternion (w, x, y, z):
// acos(1 - 2 (x^2 + y^2)), the tilt of a rotation by phi about any horizontal axis is phi.
double tilt_deg(double w, double x, double y, double z);

// Distance from p to the nearest sensed point within `radius` (+inf if none).
double nearest_sensed_distance(const SensedCloud& sensed, const Eigen::Vector3d& p, double radius);

// The nearest world point to p from the distance field's gradient (nullopt where |grad d| < 0.5,
// e.g. on a ridge between two obstacles, or for a world without obstacles).
std::optional<Eigen::Vector3d> nearest_world_point(const sim::World& world,
                                                   const Eigen::Vector3d& p);

// Cause of a collision with contact centre `contact`.
FailureCause classify_collision(const Eigen::Vector3d& contact, double robot_radius,
                                const SensedCloud& sensed, const FailureConfig& config);

// The failure record of a finished trial; nullopt for a success (kGoal). Uses log.end_time,
// log.end_position, the last sample and the last diagnostics; `world` (optional) gives the
// obstacle point of a collision.
std::optional<TrialFailure> analyse_failure(const TrialLog& log, double robot_radius,
                                            const SensedCloud& sensed, const FailureConfig& config,
                                            const sim::World* world = nullptr);

}  // namespace loong::scenario
