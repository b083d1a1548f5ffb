// Dynamic limits of a trajectory sampled along it: mass-normalised collective thrust and body
// rates from the flatness map at K+1 evenly spaced local times (tau = k T_i / K, k = 0..K) of
// every segment. Sampling at fixed fractions of each segment keeps the sample set a smooth
// function of the durations, which the min-time optimiser differentiates. This is the constraint
// set of the time allocation; between samples the limits are not enforced (with 16 samples per
// segment the overshoot between them was ~1 % on the test flights, 20 % with 8: body-rate peaks
// near the junctions are narrow).
#pragma once

#include <Eigen/Core>

#include "trajectory/flatness_map.hpp"
#include "trajectory/piecewise_quintic.hpp"
#include "trajectory/status.hpp"

namespace loong::trajectory {

struct DynamicLimits {
  double min_thrust = 1.0;   // mass-normalised [m/s^2], > 0 keeps the attitude defined
  double max_thrust = 33.0;  // DESIGN.md default
  Eigen::Vector3d max_body_rate = Eigen::Vector3d(10.0, 10.0, 0.3);  // rad/s
};

class SampledLimits {
 public:
  // Throws std::invalid_argument on non-finite or inconsistent limits or K < 1.
  SampledLimits(const DynamicLimits& limits, const FlatnessMap& flatness,
                int samples_per_segment = 16, double yaw = 0.0);

  int samples_per_segment() const { return samples_; }
  // Four values per sample: c / c_max and w_k / w_max_k (k = x, y, z).
  int num_constraints(int num_segments) const { return 4 * num_segments * (samples_ + 1); }
  const DynamicLimits& limits() const { return limits_; }
  const FlatnessMap& flatness() const { return flatness_; }

  // Lower/upper bounds of the normalised values, one per constraint.
  void bounds(int num_segments, double* lower, double* upper) const;
  // Normalised constraint values of a curve (num_constraints entries).
  Status evaluate(const PiecewiseQuintic& curve, double* values) const;
  // Largest normalised bound violation over the samples (<= 0 means feasible; positive values
  // are fractions of the limit, e.g. 0.01 = 1 % over).
  Status max_violation(const PiecewiseQuintic& curve, double* violation) const;
  // Same on a dense grid of `samples` points per segment (for validation between the samples).
  Status max_violation_dense(const PiecewiseQuintic& curve, int samples, double* violation) const;

 private:
  Status values_at(const PiecewiseQuintic& curve, int seg, double tau, double* out4) const;
  double violation_of(const double* values4) const;

  DynamicLimits limits_;
  FlatnessMap flatness_;
  int samples_;
  double yaw_;
};

}  // namespace loong::trajectory
