#include "trajectory/feasible_time_scaling.hpp"

#include <cmath>

namespace loong::trajectory {

namespace {

// Solves MINCO at lambda * T and reports the largest violation; a singular flatness map counts
// as infeasible (it happens when the curve asks for free fall or worse).
Status violation_at(const WaypointProblem& p, const Eigen::Ref<const Eigen::VectorXd>& durations,
                    double lambda, const SampledLimits& limits, MincoS3* minco,
                    Eigen::VectorXd* scratch, double* violation) {
  *scratch = lambda * durations;
  Status s = minco->solve(p.waypoints, *scratch, p.v0, p.a0, p.vf, p.af);
  if (s != Status::kOk) return s;
  s = limits.max_violation(minco->trajectory(), violation);
  if (s == Status::kFlatnessSingular) {
    *violation = 1e300;
    return Status::kOk;
  }
  return s;
}

}  // namespace

Status feasible_uniform_scaling(const WaypointProblem& problem,
                                const Eigen::Ref<const Eigen::VectorXd>& durations,
                                const SampledLimits& limits, MincoS3* minco, ScalingResult* out,
                                double rel_tol) {
  if (problem.num_segments() < 1) return Status::kNoSegments;
  if (!durations.allFinite()) return Status::kNonFiniteInput;
  if ((durations.array() <= 0.0).any()) return Status::kNonPositiveDuration;
  Eigen::VectorXd scratch(durations.size());
  double viol = 0.0;
  // Bracket [lo, hi] with lo infeasible and hi feasible.
  double hi = 1.0;
  Status s = violation_at(problem, durations, hi, limits, minco, &scratch, &viol);
  if (s != Status::kOk) return s;
  double lo = 0.0;
  if (viol > 0.0) {
    int grow = 0;
    while (viol > 0.0) {
      if (++grow > 40) return Status::kInfeasible;
      lo = hi;
      hi *= 2.0;
      s = violation_at(problem, durations, hi, limits, minco, &scratch, &viol);
      if (s != Status::kOk) return s;
    }
  } else {
    lo = hi;
    for (int shrink = 0; shrink < 40 && viol <= 0.0; ++shrink) {
      hi = lo;
      lo *= 0.5;
      s = violation_at(problem, durations, lo, limits, minco, &scratch, &viol);
      if (s != Status::kOk) return s;
    }
    if (viol <= 0.0) hi = lo;  // feasible down to 2^-40: take it
  }
  while (hi - lo > rel_tol * hi) {
    const double mid = 0.5 * (lo + hi);
    s = violation_at(problem, durations, mid, limits, minco, &scratch, &viol);
    if (s != Status::kOk) return s;
    if (viol > 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  s = violation_at(problem, durations, hi, limits, minco, &scratch, &viol);
  if (s != Status::kOk) return s;
  out->scale = hi;
  out->total_duration = hi * durations.sum();
  out->max_violation = viol;
  return Status::kOk;
}

}  // namespace loong::trajectory
