// The paper's per-trial columns (success, average speed, peak speed, flight time, computation
// time per control cycle) plus the limits a reviewer checks (minimum obstacle clearance, max
// thrust and body rate used against their limits, corridor violations), and their aggregate over
// a campaign of trials. Pure functions of the logs, so they are testable on synthetic logs.
//
// Definitions:
//   flight time    end_time of the trial (for a success: the time the goal region was reached)
//   path length    sum of |p_{k+1} - p_k| over the samples
//   average speed  path length / flight time
//   peak speed     max |v| over the samples
//   compute        thread CPU ms of each control cycle (samples 1..n); p99 is the nearest-rank
//                  percentile (the smallest value >= 99 % of the cycles)
//   clearance      min over samples of the world distance of the robot centre (the robot radius
//                  is not subtracted; +inf in a world without obstacles)
//   thrust ratio   max over samples of sum(f) / sum(f_max); collective = sum(f) / m [m/s^2]
//   rate ratio     max over samples and axes of |w_i| / w_max_i
//   corridor       samples whose position exceeds the issued corridor by more than the tolerance
// Campaign: speeds and flight times are averaged over successful trials only (as the paper's
// tables); compute statistics pool the cycles of all trials; extremes are over all trials.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "scenario/trial_log.hpp"

namespace loong::scenario {

struct MetricLimits {
  double mass = 1.0;                             // kg
  double thrust_sum_max = 1.0;                   // N, sum of rotor thrust_max
  Eigen::Vector3d body_rate_max{1.0, 1.0, 1.0};  // rad/s
  double corridor_tolerance = 0.01;              // m
};

struct TrialMetrics {
  bool success = false;
  double flight_time = 0.0, path_length = 0.0, avg_speed = 0.0, peak_speed = 0.0;
  double compute_ms_mean = 0.0, compute_ms_p99 = 0.0, compute_ms_max = 0.0;
  double mapping_ms_max = 0.0;  // the mapping stage's longest frame (a frame period is its budget)
  int cycles = 0, fallback_cycles = 0;
  double min_clearance = 0.0;
  double max_thrust_ratio = 0.0, max_collective = 0.0;  // -, m/s^2
  double max_body_rate_ratio = 0.0;
  Eigen::Vector3d max_body_rate = Eigen::Vector3d::Zero();  // rad/s per axis
  int corridor_violations = 0, corridor_cycles = 0;
  double max_corridor_excess = 0.0;  // m (0 if no corridor was issued)
};

struct CampaignMetrics {
  int trials = 0, successes = 0;
  // nullopt when no trial succeeded.
  std::optional<double> avg_speed, avg_peak_speed, avg_flight_time;
  double compute_ms_mean = 0.0, compute_ms_p99 = 0.0, compute_ms_max = 0.0;
  double mapping_ms_max = 0.0;
  double min_clearance = 0.0;
  double max_thrust_ratio = 0.0, max_collective = 0.0, max_body_rate_ratio = 0.0;
  int corridor_violations = 0;
  double max_corridor_excess = 0.0;
  double simulated_time = 0.0;  // s, summed end times
};

// Nearest-rank percentile q in (0, 1] of the values (sorted copy); 0 for an empty list.
double percentile(std::vector<double> values, double q);

// Throws std::invalid_argument for an empty log or non-positive limits.
TrialMetrics compute_trial_metrics(const TrialLog& log, const MetricLimits& limits);

CampaignMetrics aggregate(const std::vector<TrialLog>& logs, const std::vector<TrialMetrics>& m);

}  // namespace loong::scenario
