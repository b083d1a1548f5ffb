// Training data of the learned time allocation: random waypoint problems of the kind the front
// end produces (a shortened A* path through a forest, cut after M segments, the MINCO starting at
// the current velocity/acceleration and ending at rest), each solved by the Ipopt minimum-time
// allocation (MinTimeAllocator). Also the evaluation shared by the training tool and the test:
// total time against the optimiser and the thrust-limit violation along the resulting MINCO.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <random>
#include <vector>

#include "trajectory/min_time_allocation.hpp"
#include "trajectory/sampled_limits.hpp"
#include "trajectory/time_allocation_mlp.hpp"
#include "trajectory/waypoint_problem.hpp"

namespace loong::trajectory {

// Shape of the random problems. Lengths and turns follow shortened A* paths on the SUPER forest
// map (a few metres between tangent points around 0.5-1 m trees, turns mostly below 60 deg);
// start speed and acceleration are those of a quadrotor in mid-flight.
struct ProblemDistribution {
  int min_segments = 1;
  int max_segments = 12;
  double min_length = 0.5;  // segment length, log-uniform [m]
  double max_length = 12.0;
  double turn_sigma_deg = 35.0;  // heading change per vertex, normal, clamped to max_turn_deg
  double max_turn_deg = 120.0;
  double climb_sigma = 0.15;      // vertical slope dz / horizontal length, normal
  double max_start_speed = 15.0;  // |v0| uniform in [0, max], direction near the first segment
  double start_heading_sigma_deg = 30.0;
  double max_start_acceleration = 8.0;  // |a0| uniform in [0, max], random direction
};

// One random problem (vf = af = 0, waypoints relative to the start at the origin). The start
// acceleration is redrawn until the start thrust lies within the limits' middle 90 %.
WaypointProblem random_frontend_problem(const ProblemDistribution& dist,
                                        const DynamicLimits& limits, const FlatnessMap& flatness,
                                        std::mt19937& rng);

struct TimeAllocationSample {
  WaypointProblem problem;
  Eigen::VectorXd durations;  // Ipopt minimum-time durations (certified feasible at the samples)
};

struct DatasetStats {
  int attempted = 0;
  int solved = 0;  // kept: Ipopt returned kOk
  double cpu_seconds = 0.0;
};

// `count` solved problems from `seed` (failed solves are redrawn and counted in `attempted`).
// on_sample(sample, i, count) is called after each kept sample when given (progress, and
// incremental saving: the first k samples of a seed do not depend on `count`).
std::vector<TimeAllocationSample> make_time_allocation_dataset(
    const ProblemDistribution& dist, const MinTimeAllocator& allocator, const SampledLimits& limits,
    int count, unsigned seed, DatasetStats* stats = nullptr,
    const std::function<void(const TimeAllocationSample&, int, int)>& on_sample = {});

// The MLP's training matrices for the samples (columns), see TimeAllocationMlp::training_sample.
void dataset_matrices(const TimeAllocationMlp& net, const std::vector<TimeAllocationSample>& data,
                      Eigen::MatrixXd* inputs, Eigen::MatrixXd* log_targets, Eigen::MatrixXd* mask);

// The MLP against the optimiser on one problem: total time ratio T_mlp / T_opt and the largest
// thrust-limit violation max(0, c/c_max - 1) along the MINCO of the MLP durations, on `dense`
// samples per segment (between the optimiser's samples too).
struct AllocationComparison {
  double time_ratio = 0.0;
  double thrust_violation = 0.0;
  double max_violation = 0.0;  // all limits (thrust both sides, body rates), normalised
  bool ok = false;             // prediction and MINCO succeeded
};
AllocationComparison compare_with_optimum(TimeAllocationMlp& net,
                                          const TimeAllocationSample& sample,
                                          const SampledLimits& limits, int dense = 64);

struct ComparisonSummary {
  int problems = 0, failed = 0;
  double mean_time_ratio = 0.0, median_time_ratio = 0.0;
  double mean_thrust_violation = 0.0, median_thrust_violation = 0.0, max_thrust_violation = 0.0;
  double fraction_thrust_over_5pct = 0.0;
};
ComparisonSummary summarise_comparison(TimeAllocationMlp& net,
                                       const std::vector<TimeAllocationSample>& data,
                                       const SampledLimits& limits, int dense = 64);

}  // namespace loong::trajectory
