// Reference minimum-time allocation (offline; the training data of the learned allocator):
//   minimise  sum_i T_i   over the MINCO (s = 3) curve through fixed waypoints
//   s.t.      c_min <= c(t_k) <= c_max,  |w_x,y,z(t_k)| <= w_max   at the samples of SampledLimits,
// solved with Ipopt (TNLP interface). Variables are x_i = log T_i, which keeps every duration
// positive without bounds becoming active and makes the problem scale-free. Objective and its
// gradient are exact (sum exp x_i); the constraint Jacobian (dense: MINCO couples all segments)
// is by central finite differences in x with step 1e-6 (2M MINCO solves per evaluation, cheap
// next to Ipopt's linear algebra); the Hessian is Ipopt's limited-memory quasi-Newton.
// The start is the feasible uniform scaling of the given durations, and the final durations
// are scaled up by the (tiny) factor needed to remove any residual violation Ipopt leaves within
// its tolerance, so the result is feasible at every sample.
#pragma once

#include <Eigen/Core>

#include "trajectory/sampled_limits.hpp"
#include "trajectory/status.hpp"
#include "trajectory/waypoint_problem.hpp"

namespace loong::trajectory {

struct MinTimeOptions {
  int max_iterations = 300;
  double tolerance = 1e-7;     // Ipopt tol and constr_viol_tol (normalised constraints)
  double min_duration = 1e-2;  // bounds on each T_i [s]
  double max_duration = 1e3;
  int print_level = 0;  // Ipopt print_level
};

struct MinTimeResult {
  Eigen::VectorXd durations;  // optimised and certified feasible
  double total_duration = 0.0;
  double initial_total = 0.0;    // feasible scaling of the initial guess (the baseline)
  double ipopt_total = 0.0;      // Ipopt's own optimum before the feasibility clean-up
  double ipopt_violation = 0.0;  // max normalised violation at Ipopt's point
  double max_violation = 0.0;    // at the returned durations (<= 0)
  int iterations = 0;
  int ipopt_status = 0;  // Ipopt::ApplicationReturnStatus
};

class MinTimeAllocator {
 public:
  MinTimeAllocator(const SampledLimits& limits, const MinTimeOptions& options = {});

  // initial_durations: e.g. heuristic_durations(); any positive values work.
  Status optimize(const WaypointProblem& problem,
                  const Eigen::Ref<const Eigen::VectorXd>& initial_durations,
                  MinTimeResult* result) const;

 private:
  SampledLimits limits_;
  MinTimeOptions options_;
};

}  // namespace loong::trajectory
