// Arc-length re-parameterisation of a PiecewiseQuintic for the MPCC path: a table t -> s built by
// Gauss-Legendre quadrature of |p'(t)| on a fixed number of sub-intervals per segment, inverted
// s -> t by a safeguarded Newton iteration (Newton on s(t) - s* with derivative |p'(t)|, falling
// back to bisection where |p'| vanishes, e.g. at rest-to-rest end points). The MPCC consumes the
// path through its progress variable theta = arc length: p_d(theta), unit tangent t(theta) and
// curvature kappa(theta), sampled per stage. Storage is reserved at construction.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajectory/piecewise_quintic.hpp"
#include "trajectory/status.hpp"

namespace loong::trajectory {

struct PathSample {
  double theta = 0.0;  // arc length actually used (clamped to [0, total length])
  double time = 0.0;   // curve time at that arc length
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();  // unit length
  double curvature = 0.0;                              // |p' x p''| / |p'|^3 [1/m]
};

class ArcLengthTable {
 public:
  ArcLengthTable(int max_segments, int subintervals_per_segment = 16);

  // Builds the table of `curve`; the curve must stay alive and unchanged while the table is used.
  Status build(const PiecewiseQuintic& curve);

  double total_length() const { return ready_ ? knot_s_[num_knots_ - 1] : 0.0; }

  // Arc length from the start to curve time t (t clamped to [0, T]).
  Status length_at(double t, double* s) const;
  // Curve time at arc length s (s clamped to [0, total_length()]).
  Status time_at(double s, double* t) const;

  // p_d, unit tangent and curvature at progress theta (clamped to [0, total_length()]).
  Status sample(double theta, PathSample* out) const;
  // Per-stage samples for the MPCC: thetas[k] -> out[k], k < n.
  Status sample_stages(const double* thetas, int n, PathSample* out) const;

 private:
  // int_{tau0}^{tau1} |p'| over a piece of segment `seg` by 5-point Gauss-Legendre.
  double segment_length(int seg, double tau0, double tau1) const;
  // Tangent and curvature at time t; at points where p' = 0 the tangent is the direction of the
  // first non-vanishing derivative.
  void tangent_and_curvature(double t, Eigen::Vector3d* tangent, double* curvature) const;

  int max_segments_, subintervals_;
  const PiecewiseQuintic* curve_ = nullptr;
  bool ready_ = false;
  int num_knots_ = 0;
  std::vector<double> knot_t_;  // global times of the knots
  std::vector<double> knot_s_;  // arc length at the knots
};

}  // namespace loong::trajectory
