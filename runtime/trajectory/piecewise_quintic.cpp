#include "trajectory/piecewise_quintic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::trajectory {

PiecewiseQuintic::PiecewiseQuintic(int max_segments) {
  if (max_segments < 1) {
    throw std::invalid_argument("PiecewiseQuintic: max_segments must be >= 1, got " +
                                std::to_string(max_segments));
  }
  coeffs_.assign(max_segments, Coeffs::Zero());
  durations_.assign(max_segments, 0.0);
  start_times_.assign(max_segments + 1, 0.0);
}

Status PiecewiseQuintic::set(int num_segments, const double* durations, const Coeffs* coeffs) {
  if (num_segments < 1) return Status::kNoSegments;
  if (num_segments > capacity()) return Status::kTooManySegments;
  for (int i = 0; i < num_segments; ++i) {
    if (!std::isfinite(durations[i]) || !coeffs[i].allFinite()) return Status::kNonFiniteInput;
    if (durations[i] <= 0.0) return Status::kNonPositiveDuration;
  }
  num_segments_ = num_segments;
  for (int i = 0; i < num_segments; ++i) {
    durations_[i] = durations[i];
    coeffs_[i] = coeffs[i];
  }
  update_start_times();
  return Status::kOk;
}

void PiecewiseQuintic::update_start_times() {
  start_times_[0] = 0.0;
  for (int i = 0; i < num_segments_; ++i) start_times_[i + 1] = start_times_[i] + durations_[i];
}

void PiecewiseQuintic::locate(double t, int* seg, double* tau) const {
  if (num_segments_ == 0) {
    *seg = 0;
    *tau = 0.0;
    return;
  }
  t = std::clamp(t, 0.0, total_duration());
  // upper_bound over the interior start times gives the segment containing t; the last segment
  // owns its right end point.
  const double* begin = start_times_.data() + 1;
  const double* end = start_times_.data() + num_segments_;
  int i = static_cast<int>(std::upper_bound(begin, end, t) - begin);
  *seg = i;
  *tau = std::clamp(t - start_times_[i], 0.0, durations_[i]);
}

Eigen::Vector3d PiecewiseQuintic::segment_derivative(int seg, double tau, int order) const {
  const Coeffs& c = coeffs_[seg];
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  if (order < 0 || order > 5) return out;
  // Horner on the order-th derivative: d^k/dt^k tau^j = j!/(j-k)! tau^(j-k).
  for (int j = 5; j >= order; --j) {
    double falling = 1.0;
    for (int m = 0; m < order; ++m) falling *= static_cast<double>(j - m);
    out = out * tau + falling * c.col(j);
  }
  return out;
}

Eigen::Vector3d PiecewiseQuintic::derivative(double t, int order) const {
  if (num_segments_ == 0) return Eigen::Vector3d::Zero();
  int seg = 0;
  double tau = 0.0;
  locate(t, &seg, &tau);
  return segment_derivative(seg, tau, order);
}

double PiecewiseQuintic::jerk_energy() const {
  double energy = 0.0;
  for (int i = 0; i < num_segments_; ++i) {
    const Coeffs& c = coeffs_[i];
    const double T = durations_[i];
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    // jerk = 6 c3 + 24 c4 tau + 60 c5 tau^2, squared and integrated over [0, T].
    energy += 36.0 * c.col(3).squaredNorm() * T + 144.0 * c.col(3).dot(c.col(4)) * T2 +
              (192.0 * c.col(4).squaredNorm() + 240.0 * c.col(3).dot(c.col(5))) * T3 +
              720.0 * c.col(4).dot(c.col(5)) * T4 + 720.0 * c.col(5).squaredNorm() * T5;
  }
  return energy;
}

}  // namespace loong::trajectory
