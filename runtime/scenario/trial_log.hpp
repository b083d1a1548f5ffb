// What the runner records of one trial: one sample per control tick, taken after the plant step
// (sample 0 is the initial state at t = 0 with no cycle data), and how the trial ended.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace loong::scenario {

enum class TrialOutcome {
  kGoal,           // reached the goal region (success)
  kCollision,      // the robot sphere touched an obstacle (world truth)
  kSolverFailure,  // the controller gave up, or fell back too many cycles in a row
  kTimeLimit,      // the time limit passed first
  kPlantFailure,   // CVODE failed to integrate (reported, never expected)
};

const char* to_string(TrialOutcome o);

struct TrialSample {
  double time = 0.0;                                    // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   // true, world frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   // true, world frame
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  // true, body frame
  double thrust_sum = 0.0;                              // N, sum of the true rotor thrust states
  double clearance = 0.0;        // m, world distance of the position (+inf: no obstacle)
  double compute_ms = 0.0;       // thread CPU time of the controller step leading here
  double corridor_excess = 0.0;  // m, max face excess of position w.r.t. the issued corridor
  bool has_corridor = false;     // the controller issued a corridor on this cycle
  bool fallback = false;         // the controller reported kFallback on this cycle
};

struct TrialLog {
  std::vector<TrialSample> samples;  // samples[0]: initial state
  TrialOutcome outcome = TrialOutcome::kTimeLimit;
  std::string message;    // detail of the outcome (e.g. the solver's last message)
  double end_time = 0.0;  // s, time at which the outcome was decided
};

}  // namespace loong::scenario
