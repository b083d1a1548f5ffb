// Smallest uniform factor lambda such that the MINCO curve with durations lambda * T satisfies
// the sampled limits, by bracketing and bisection. For rest-to-rest problems scaling all
// durations is an exact time scaling of the same geometric curve (velocities scale 1/lambda,
// accelerations 1/lambda^2), so feasibility is essentially monotone in lambda. This is the
// baseline the Ipopt min-time allocation must beat.
#pragma once

#include <Eigen/Core>

#include "trajectory/minco_s3.hpp"
#include "trajectory/sampled_limits.hpp"
#include "trajectory/status.hpp"
#include "trajectory/waypoint_problem.hpp"

namespace loong::trajectory {

struct ScalingResult {
  double scale = 1.0;           // lambda
  double total_duration = 0.0;  // lambda * sum T
  double max_violation = 0.0;   // at the returned scale (<= 0)
};

// `minco` is used as workspace and holds the scaled solution afterwards. Relative accuracy of
// lambda: rel_tol.
Status feasible_uniform_scaling(const WaypointProblem& problem,
                                const Eigen::Ref<const Eigen::VectorXd>& durations,
                                const SampledLimits& limits, MincoS3* minco, ScalingResult* out,
                                double rel_tol = 1e-4);

}  // namespace loong::trajectory
