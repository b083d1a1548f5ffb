// A mission (start, goal, initial yaw) and the start perturbation of repeated trials: as in the
// LOONG paper, each trial starts at a random point within `start_radius` of the nominal start
// (uniform over the horizontal disc, so the flight height is kept) with a yaw within
// +-`yaw_range` of the heading to the goal, drawn from the campaign seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/world.hpp"

namespace loong::scenario {

struct Mission {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // rad, initial heading (body x axis), about world z
};

struct StartPerturbation {
  double start_radius = 2.0;                                 // m
  double yaw_range = 10.0 * 3.14159265358979323846 / 180.0;  // rad, +-
};

// Heading of the horizontal direction start -> goal (0 if the goal is straight above).
double heading_to_goal(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

// Checks a nominal mission against the world: finite points, goal != start, neither within
// robot_radius of an obstacle. Throws std::invalid_argument with a message naming "start" or
// "goal", the point and its clearance.
void validate_mission(const Mission& mission, const sim::World& world, double robot_radius);

// The trials of a campaign. trials == 1: the nominal mission unchanged. trials > 1: each start
// perturbed as above (seeded, reproducible); a perturbed start that lands within robot_radius of
// an obstacle is redrawn (up to 100 times, then std::runtime_error).
std::vector<Mission> make_trials(const Mission& nominal, int trials, std::uint64_t seed,
                                 const StartPerturbation& perturbation, const sim::World& world,
                                 double robot_radius);

}  // namespace loong::scenario
