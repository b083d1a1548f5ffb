// Dynamic limits of a trajectory sampled along it: mass-normalised collective thrust and body
// rates from the flatness map at K+1 evenly spaced local times (tau = k T_i / K, k = 0..K) of
// every segment. Sampling at fixed fractions of each segment keeps the sample set a smooth
// function of the durations, which the min-time optimiser differentiates. This is the constraint
// set of the time allocation; between samples the limits are not enforced (with 16 samples per
// segment the overshoot between them was ~1 % on the test flights, 20 % with 8: body-rate peaks
// near the junctions are narrow).
//
// Yaw: the MINCO polynomial has no yaw, and the MPCC neither tracks nor costs it, so yaw is free.
// Holding yaw at a constant (YawMode::kHeld) makes the body z rate -pitch' sin(roll)-like terms of
// the held heading: in a banked turn it exceeds the 0.3 rad/s yaw limit although the vehicle can
// fly the same curve with no yaw rate at all (turning its heading with the path: "minimal twist",
// w_z = 0). With equal x/y drag the thrust direction z_B = (a - g + d v) / |a - g + d v| and the
// thrust do not depend on yaw, and |(w_x, w_y)| = |z_B'| for every heading, so YawMode::kFree
// checks the thrust and the tilt rate |z_B'| <= min(w_max_x, w_max_y) (sufficient for the x/y
// rate box at any heading) with w_z = 0: two values per sample instead of four.
#pragma once

#include <Eigen/Core>

#include "trajectory/flatness_map.hpp"
#include "trajectory/piecewise_quintic.hpp"
#include "trajectory/status.hpp"

namespace loong::trajectory {

enum class YawMode {
  kHeld,  // yaw constant (SampledLimits' yaw): thrust and the three body rates at that heading
  kFree,  // yaw follows the curve with w_z = 0: thrust and the tilt rate (needs drag x == y)
};

struct DynamicLimits {
  double min_thrust = 1.0;   // mass-normalised [m/s^2], > 0 keeps the attitude defined
  double max_thrust = 33.0;  // DESIGN.md default
  Eigen::Vector3d max_body_rate = Eigen::Vector3d(10.0, 10.0, 0.3);  // rad/s
  YawMode yaw_mode = YawMode::kHeld;
};

// DESIGN.md's thrust and body-rate limits with yaw free, as the MPCC flies a reference (it
// neither tracks nor costs yaw): what the front end checks the MLP's durations against.
DynamicLimits yaw_free_limits();

class SampledLimits {
 public:
  // Throws std::invalid_argument on non-finite or inconsistent limits or K < 1, and for
  // YawMode::kFree with unequal x/y drag (the thrust direction would depend on the heading).
  SampledLimits(const DynamicLimits& limits, const FlatnessMap& flatness,
                int samples_per_segment = 16, double yaw = 0.0);

  int samples_per_segment() const { return samples_; }
  // Values per sample: kHeld c / c_max and w_k / w_max_k (k = x, y, z); kFree c / c_max and
  // |z_B'| / min(w_max_x, w_max_y).
  int values_per_sample() const { return limits_.yaw_mode == YawMode::kFree ? 2 : 4; }
  int num_constraints(int num_segments) const {
    return values_per_sample() * num_segments * (samples_ + 1);
  }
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
  Status values_at(const PiecewiseQuintic& curve, int seg, double tau, double* out) const;
  double violation_of(const double* values) const;

  DynamicLimits limits_;
  FlatnessMap flatness_;
  int samples_;
  double yaw_;
};

}  // namespace loong::trajectory
