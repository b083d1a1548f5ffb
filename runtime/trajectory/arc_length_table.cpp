#include "trajectory/arc_length_table.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::trajectory {

namespace {

// 5-point Gauss-Legendre rule on [-1, 1] (exact for polynomials of degree 9).
constexpr double kGaussNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
constexpr double kGaussWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                     0.4786286704993665, 0.2369268850561891};

// Speeds below this are treated as "at rest": the tangent then comes from higher derivatives.
constexpr double kRestSpeed = 1e-9;

}  // namespace

ArcLengthTable::ArcLengthTable(int max_segments, int subintervals_per_segment)
    : max_segments_(max_segments), subintervals_(subintervals_per_segment) {
  if (max_segments < 1 || subintervals_per_segment < 1) {
    throw std::invalid_argument(
        "ArcLengthTable: max_segments and subintervals_per_segment must be >= 1 (got " +
        std::to_string(max_segments) + ", " + std::to_string(subintervals_per_segment) + ")");
  }
  knot_t_.assign(static_cast<size_t>(max_segments) * subintervals_ + 1, 0.0);
  knot_s_.assign(knot_t_.size(), 0.0);
}

double ArcLengthTable::segment_length(int seg, double tau0, double tau1) const {
  const double half = 0.5 * (tau1 - tau0), mid = 0.5 * (tau1 + tau0);
  double sum = 0.0;
  for (int k = 0; k < 5; ++k) {
    sum +=
        kGaussWeights[k] * curve_->segment_derivative(seg, mid + half * kGaussNodes[k], 1).norm();
  }
  return half * sum;
}

Status ArcLengthTable::build(const PiecewiseQuintic& curve) {
  ready_ = false;
  const int m = curve.num_segments();
  if (m < 1) return Status::kNotReady;
  if (m > max_segments_) return Status::kTooManySegments;
  curve_ = &curve;
  num_knots_ = m * subintervals_ + 1;
  knot_t_[0] = 0.0;
  knot_s_[0] = 0.0;
  int idx = 0;
  for (int i = 0; i < m; ++i) {
    const double T = curve.duration(i), t0 = curve.start_time(i);
    for (int k = 0; k < subintervals_; ++k) {
      const double tau0 = T * k / subintervals_, tau1 = T * (k + 1) / subintervals_;
      knot_s_[idx + 1] = knot_s_[idx] + segment_length(i, tau0, tau1);
      knot_t_[idx + 1] = t0 + tau1;
      ++idx;
    }
  }
  if (!std::isfinite(knot_s_[num_knots_ - 1])) return Status::kNonFiniteInput;
  ready_ = true;
  return Status::kOk;
}

Status ArcLengthTable::length_at(double t, double* s) const {
  if (!ready_) return Status::kNotReady;
  if (!std::isfinite(t)) return Status::kNonFiniteInput;
  t = std::clamp(t, 0.0, curve_->total_duration());
  int seg = 0;
  double tau = 0.0;
  curve_->locate(t, &seg, &tau);
  const double T = curve_->duration(seg);
  const int k = std::min(subintervals_ - 1, static_cast<int>(tau / T * subintervals_));
  const int idx = seg * subintervals_ + k;
  *s = knot_s_[idx] + segment_length(seg, T * k / subintervals_, tau);
  return Status::kOk;
}

Status ArcLengthTable::time_at(double s, double* t) const {
  if (!ready_) return Status::kNotReady;
  if (!std::isfinite(s)) return Status::kNonFiniteInput;
  const double total = total_length();
  s = std::clamp(s, 0.0, total);
  // Knot interval [idx, idx+1] with knot_s_[idx] <= s <= knot_s_[idx+1].
  const double* begin = knot_s_.data();
  const double* end = begin + num_knots_;
  int idx = static_cast<int>(std::upper_bound(begin, end, s) - begin) - 1;
  idx = std::clamp(idx, 0, num_knots_ - 2);
  const int seg = idx / subintervals_;
  const int k = idx % subintervals_;
  const double T = curve_->duration(seg);
  double lo = T * k / subintervals_, hi = T * (k + 1) / subintervals_;
  const double s_lo = knot_s_[idx], ds = knot_s_[idx + 1] - s_lo;
  const double tau0 = lo;
  if (!(ds > 0.0)) {  // the curve stands still on this interval
    *t = curve_->start_time(seg) + lo;
    return Status::kOk;
  }
  double tau = lo + (hi - lo) * (s - s_lo) / ds;
  const double tol = 1e-13 * std::max(1.0, total);
  for (int it = 0; it < 60; ++it) {
    const double f = s_lo + segment_length(seg, tau0, tau) - s;
    if (std::abs(f) <= tol) break;
    if (f > 0.0) {
      hi = tau;
    } else {
      lo = tau;
    }
    const double speed = curve_->segment_derivative(seg, tau, 1).norm();
    double next = speed > kRestSpeed ? tau - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    tau = next;
    if (hi - lo <= 1e-15 * std::max(1.0, T)) break;
  }
  *t = curve_->start_time(seg) + tau;
  return Status::kOk;
}

void ArcLengthTable::tangent_and_curvature(double t, Eigen::Vector3d* tangent,
                                           double* curvature) const {
  const Eigen::Vector3d v = curve_->derivative(t, 1);
  const Eigen::Vector3d a = curve_->derivative(t, 2);
  const double speed = v.norm();
  if (speed > kRestSpeed) {
    *tangent = v / speed;
    *curvature = v.cross(a).norm() / (speed * speed * speed);
    return;
  }
  // At rest the path's tangent is the limit of v/|v|, the direction of the first non-zero
  // derivative. The curvature of a generic curve diverges at a rest point (|v x a| ~ t^4 while
  // |v|^3 ~ t^6), and right next to it round-off in v dominates; we report the curvature a small
  // arc length (1e-4 of the path) away, where it is well defined and what a controller can use.
  for (int order = 2; order <= 5; ++order) {
    const Eigen::Vector3d d = curve_->derivative(t, order);
    if (d.norm() > kRestSpeed) {
      *tangent = d.normalized();
      break;
    }
  }
  *curvature = 0.0;
  double s_here = 0.0, t_side = t;
  if (length_at(t, &s_here) != Status::kOk) return;
  const double total = total_length(), ds = 1e-4 * total;
  const double s_side = (s_here + ds <= total) ? s_here + ds : s_here - ds;
  if (time_at(s_side, &t_side) != Status::kOk) return;
  const Eigen::Vector3d v2 = curve_->derivative(t_side, 1);
  const Eigen::Vector3d a2 = curve_->derivative(t_side, 2);
  const double sp2 = v2.norm();
  if (sp2 > kRestSpeed) *curvature = v2.cross(a2).norm() / (sp2 * sp2 * sp2);
}

Status ArcLengthTable::sample(double theta, PathSample* out) const {
  if (!ready_) return Status::kNotReady;
  if (!std::isfinite(theta)) return Status::kNonFiniteInput;
  const double s = std::clamp(theta, 0.0, total_length());
  double t = 0.0;
  Status st = time_at(s, &t);
  if (st != Status::kOk) return st;
  out->theta = s;
  out->time = t;
  out->position = curve_->position(t);
  tangent_and_curvature(t, &out->tangent, &out->curvature);
  return Status::kOk;
}

Status ArcLengthTable::sample_stages(const double* thetas, int n, PathSample* out) const {
  for (int k = 0; k < n; ++k) {
    Status st = sample(thetas[k], &out[k]);
    if (st != Status::kOk) return st;
  }
  return Status::kOk;
}

}  // namespace loong::trajectory
