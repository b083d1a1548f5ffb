#include "trajectory/sampled_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace loong::trajectory {

SampledLimits::SampledLimits(const DynamicLimits& limits, const FlatnessMap& flatness,
                             int samples_per_segment, double yaw)
    : limits_(limits), flatness_(flatness), samples_(samples_per_segment), yaw_(yaw) {
  if (samples_per_segment < 1) {
    throw std::invalid_argument("SampledLimits: samples_per_segment must be >= 1");
  }
  if (!std::isfinite(limits.min_thrust) || !std::isfinite(limits.max_thrust) ||
      !limits.max_body_rate.allFinite() || limits.max_thrust <= 0.0 ||
      limits.min_thrust >= limits.max_thrust || (limits.max_body_rate.array() <= 0.0).any()) {
    throw std::invalid_argument(
        "SampledLimits: need finite limits with min_thrust < max_thrust, max_thrust > 0 and "
        "max_body_rate > 0");
  }
  if (!std::isfinite(yaw)) throw std::invalid_argument("SampledLimits: yaw must be finite");
  if (limits.yaw_mode == YawMode::kFree && flatness.drag().x() != flatness.drag().y()) {
    throw std::invalid_argument(
        "SampledLimits: yaw_mode kFree needs equal x and y drag (the thrust direction would "
        "depend on the heading)");
  }
}

DynamicLimits yaw_free_limits() {
  DynamicLimits l;
  l.yaw_mode = YawMode::kFree;
  return l;
}

void SampledLimits::bounds(int num_segments, double* lower, double* upper) const {
  const int n = num_constraints(num_segments);
  const int per = values_per_sample();
  for (int i = 0; i < n; i += per) {
    lower[i] = limits_.min_thrust / limits_.max_thrust;
    upper[i] = 1.0;
    for (int k = 1; k < per; ++k) {
      lower[i + k] = -1.0;  // the tilt rate is >= 0: its lower bound never binds
      upper[i + k] = 1.0;
    }
  }
}

Status SampledLimits::values_at(const PiecewiseQuintic& curve, int seg, double tau,
                                double* out) const {
  FlatOutput flat;
  flat.velocity = curve.segment_derivative(seg, tau, 1);
  flat.acceleration = curve.segment_derivative(seg, tau, 2);
  flat.jerk = curve.segment_derivative(seg, tau, 3);
  if (limits_.yaw_mode == YawMode::kFree) {
    double thrust = 0.0, tilt_rate = 0.0;
    const Status s = flatness_.thrust_and_tilt_rate(flat, &thrust, &tilt_rate);
    if (s != Status::kOk) return s;
    out[0] = thrust / limits_.max_thrust;
    out[1] = tilt_rate / std::min(limits_.max_body_rate.x(), limits_.max_body_rate.y());
    return Status::kOk;
  }
  flat.yaw = yaw_;
  FlatState state;
  const Status s = flatness_.compute(flat, &state);
  if (s != Status::kOk) return s;
  out[0] = state.thrust / limits_.max_thrust;
  for (int k = 0; k < 3; ++k) out[1 + k] = state.body_rates[k] / limits_.max_body_rate[k];
  return Status::kOk;
}

Status SampledLimits::evaluate(const PiecewiseQuintic& curve, double* values) const {
  const int m = curve.num_segments();
  if (m < 1) return Status::kNotReady;
  int idx = 0;
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k <= samples_; ++k) {
      const Status s = values_at(curve, i, curve.duration(i) * k / samples_, values + idx);
      if (s != Status::kOk) return s;
      idx += values_per_sample();
    }
  }
  return Status::kOk;
}

double SampledLimits::violation_of(const double* v) const {
  const double lo = limits_.min_thrust / limits_.max_thrust;
  double worst = std::max(v[0] - 1.0, lo - v[0]);
  for (int k = 1; k < values_per_sample(); ++k) worst = std::max(worst, std::abs(v[k]) - 1.0);
  return worst;
}

Status SampledLimits::max_violation_dense(const PiecewiseQuintic& curve, int samples,
                                          double* violation) const {
  const int m = curve.num_segments();
  if (m < 1) return Status::kNotReady;
  if (samples < 1) return Status::kOutOfRange;
  double worst = -1e300;
  double v[4];
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k <= samples; ++k) {
      const Status s = values_at(curve, i, curve.duration(i) * k / samples, v);
      if (s != Status::kOk) return s;
      worst = std::max(worst, violation_of(v));
    }
  }
  *violation = worst;
  return Status::kOk;
}

Status SampledLimits::max_violation(const PiecewiseQuintic& curve, double* violation) const {
  return max_violation_dense(curve, samples_, violation);
}

}  // namespace loong::trajectory
