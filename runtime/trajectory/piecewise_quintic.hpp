// A piecewise quintic 3-D curve p(t): the common representation of the minimum-jerk MINCO output,
// consumed by the arc-length table, the flatness map and the time allocators. Storage for
// `max_segments` segments is reserved at construction so that rebuilding and evaluating never
// allocate (the planner rebuilds it every control cycle).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajectory/status.hpp"

namespace loong::trajectory {

class PiecewiseQuintic {
 public:
  // Column j of a segment's coefficient matrix multiplies tau^j, with tau in [0, T_i] the time
  // since the start of that segment (local time keeps the monomials well scaled).
  using Coeffs = Eigen::Matrix<double, 3, 6>;

  explicit PiecewiseQuintic(int max_segments);

  int capacity() const { return static_cast<int>(coeffs_.size()); }
  int num_segments() const { return num_segments_; }
  double total_duration() const { return num_segments_ > 0 ? start_times_[num_segments_] : 0.0; }
  double duration(int seg) const { return durations_[seg]; }
  double start_time(int seg) const { return start_times_[seg]; }
  const Coeffs& coefficients(int seg) const { return coeffs_[seg]; }

  // Sets the curve from explicit coefficients (used by MINCO, and by tests to build curves with
  // analytic arc length). Checks count, finiteness and positive durations.
  Status set(int num_segments, const double* durations, const Coeffs* coeffs);

  // Segment index and local time for global time t; t is clamped to [0, total_duration()].
  void locate(double t, int* seg, double* tau) const;

  // order-th derivative (0..5) at global time t (clamped), or at local time tau of a segment.
  Eigen::Vector3d derivative(double t, int order) const;
  Eigen::Vector3d segment_derivative(int seg, double tau, int order) const;

  Eigen::Vector3d position(double t) const { return derivative(t, 0); }
  Eigen::Vector3d velocity(double t) const { return derivative(t, 1); }
  Eigen::Vector3d acceleration(double t) const { return derivative(t, 2); }
  Eigen::Vector3d jerk(double t) const { return derivative(t, 3); }
  Eigen::Vector3d snap(double t) const { return derivative(t, 4); }

  // Integral of |p'''(t)|^2 over the whole curve, in closed form.
  double jerk_energy() const;

 private:
  friend class MincoS3;
  // Recomputes the cumulative start times after durations changed.
  void update_start_times();

  int num_segments_ = 0;
  std::vector<Coeffs> coeffs_;
  std::vector<double> durations_;
  std::vector<double> start_times_;  // num_segments_ + 1 entries are valid
};

}  // namespace loong::trajectory
