#include "trajectory/minco_s3.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::trajectory {

namespace {
constexpr int kBandwidth = 6;  // 2s for s = 3
}  // namespace

MincoS3::MincoS3(int max_segments)
    : max_segments_(max_segments),
      lu_(6 * std::max(max_segments, 1), kBandwidth, kBandwidth),
      traj_(std::max(max_segments, 1)) {
  if (max_segments < 1) {
    throw std::invalid_argument("MincoS3: max_segments must be >= 1, got " +
                                std::to_string(max_segments));
  }
  rhs_.setZero(6 * max_segments, 3);
  adjoint_.setZero(6 * max_segments, 3);
}

void MincoS3::fill_matrix(const Eigen::Ref<const Eigen::VectorXd>& durations) {
  const int m = static_cast<int>(durations.size());
  lu_.at(0, 0) = 1.0;
  lu_.at(1, 1) = 1.0;
  lu_.at(2, 2) = 2.0;
  for (int i = 0; i < m - 1; ++i) {
    const double T = durations[i];
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const int r = 6 * i + 3, c = 6 * i;
    // jerk continuity
    lu_.at(r, c + 3) = 6.0;
    lu_.at(r, c + 4) = 24.0 * T;
    lu_.at(r, c + 5) = 60.0 * T2;
    lu_.at(r, c + 9) = -6.0;
    // snap continuity
    lu_.at(r + 1, c + 4) = 24.0;
    lu_.at(r + 1, c + 5) = 120.0 * T;
    lu_.at(r + 1, c + 10) = -24.0;
    // waypoint position, then position continuity
    const double pw[6] = {1.0, T, T2, T3, T4, T5};
    for (int j = 0; j < 6; ++j) {
      lu_.at(r + 2, c + j) = pw[j];
      lu_.at(r + 3, c + j) = pw[j];
    }
    lu_.at(r + 3, c + 6) = -1.0;
    // velocity continuity
    const double vw[6] = {0.0, 1.0, 2.0 * T, 3.0 * T2, 4.0 * T3, 5.0 * T4};
    for (int j = 1; j < 6; ++j) lu_.at(r + 4, c + j) = vw[j];
    lu_.at(r + 4, c + 7) = -1.0;
    // acceleration continuity
    const double aw[6] = {0.0, 0.0, 2.0, 6.0 * T, 12.0 * T2, 20.0 * T3};
    for (int j = 2; j < 6; ++j) lu_.at(r + 5, c + j) = aw[j];
    lu_.at(r + 5, c + 8) = -2.0;
  }
  const double T = durations[m - 1];
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const int r = 6 * m - 3, c = 6 * (m - 1);
  const double pw[6] = {1.0, T, T2, T3, T4, T5};
  const double vw[6] = {0.0, 1.0, 2.0 * T, 3.0 * T2, 4.0 * T3, 5.0 * T4};
  const double aw[6] = {0.0, 0.0, 2.0, 6.0 * T, 12.0 * T2, 20.0 * T3};
  for (int j = 0; j < 6; ++j) {
    lu_.at(r, c + j) = pw[j];
    if (j >= 1) lu_.at(r + 1, c + j) = vw[j];
    if (j >= 2) lu_.at(r + 2, c + j) = aw[j];
  }
}

Status MincoS3::solve(const Eigen::Ref<const Eigen::Matrix3Xd>& waypoints,
                      const Eigen::Ref<const Eigen::VectorXd>& durations, const Eigen::Vector3d& v0,
                      const Eigen::Vector3d& a0, const Eigen::Vector3d& vf,
                      const Eigen::Vector3d& af) {
  const int m = static_cast<int>(durations.size());
  if (m < 1) return Status::kNoSegments;
  if (m > max_segments_) return Status::kTooManySegments;
  if (waypoints.cols() != m + 1) return Status::kNoSegments;
  if (!waypoints.allFinite() || !durations.allFinite() || !v0.allFinite() || !a0.allFinite() ||
      !vf.allFinite() || !af.allFinite()) {
    return Status::kNonFiniteInput;
  }
  for (int i = 0; i < m; ++i) {
    if (durations[i] <= 0.0) return Status::kNonPositiveDuration;
  }

  const int n = 6 * m;
  Status s = lu_.reset(n);
  if (s != Status::kOk) return s;
  fill_matrix(durations);

  auto b = rhs_.topRows(n);
  b.setZero();
  b.row(0) = waypoints.col(0).transpose();
  b.row(1) = v0.transpose();
  b.row(2) = a0.transpose();
  for (int i = 0; i < m - 1; ++i) b.row(6 * i + 5) = waypoints.col(i + 1).transpose();
  b.row(n - 3) = waypoints.col(m).transpose();
  b.row(n - 2) = vf.transpose();
  b.row(n - 1) = af.transpose();

  s = lu_.factorize();
  if (s != Status::kOk) return s;
  lu_.solve(b);
  if (!b.allFinite()) return Status::kSingularSystem;

  traj_.num_segments_ = m;
  for (int i = 0; i < m; ++i) {
    traj_.durations_[i] = durations[i];
    traj_.coeffs_[i] = b.middleRows(6 * i, 6).transpose();
  }
  traj_.update_start_times();
  return Status::kOk;
}

Status MincoS3::energy_gradient(Eigen::Ref<Eigen::Matrix3Xd> grad_waypoints,
                                Eigen::Ref<Eigen::VectorXd> grad_durations) {
  const int m = traj_.num_segments();
  if (m < 1) return Status::kNotReady;
  if (grad_waypoints.cols() != m - 1 || grad_durations.size() != m) return Status::kOutOfRange;
  const int n = 6 * m;

  // dE/dc per segment (rows c0..c5), and the explicit dE/dT at fixed coefficients.
  auto g = adjoint_.topRows(n);
  g.setZero();
  for (int i = 0; i < m; ++i) {
    const PiecewiseQuintic::Coeffs& c = traj_.coeffs_[i];
    const double T = traj_.durations_[i];
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const Eigen::Vector3d c3 = c.col(3), c4 = c.col(4), c5 = c.col(5);
    g.row(6 * i + 3) = (72.0 * c3 * T + 144.0 * c4 * T2 + 240.0 * c5 * T3).transpose();
    g.row(6 * i + 4) = (144.0 * c3 * T2 + 384.0 * c4 * T3 + 720.0 * c5 * T4).transpose();
    g.row(6 * i + 5) = (240.0 * c3 * T3 + 720.0 * c4 * T4 + 1440.0 * c5 * T5).transpose();
    // Jerk at the segment end: d/dT of int_0^T |jerk|^2 at fixed c is |jerk(T)|^2.
    const Eigen::Vector3d jerk_end = 6.0 * c3 + 24.0 * c4 * T + 60.0 * c5 * T2;
    grad_durations[i] = jerk_end.squaredNorm();
  }
  // The system matrix is still factorised from the last solve().
  lu_.solve_transposed(g);

  // Waypoint q_{i+1} enters row 6i+5 of the right-hand side with coefficient 1.
  for (int i = 0; i < m - 1; ++i) grad_waypoints.col(i) = g.row(6 * i + 5).transpose();

  // dE/dT_i -= G^T (dA/dT_i) c: only the rows of junction i (or the end rows) depend on T_i,
  // and only through segment i's coefficients.
  for (int i = 0; i < m; ++i) {
    const PiecewiseQuintic::Coeffs& c = traj_.coeffs_[i];
    const double T = traj_.durations_[i];
    const Eigen::Vector3d dpos = traj_.segment_derivative(i, T, 1);  // d/dT of sum c_j T^j
    const Eigen::Vector3d dvel = traj_.segment_derivative(i, T, 2);
    const Eigen::Vector3d dacc = traj_.segment_derivative(i, T, 3);
    double corr = 0.0;
    if (i < m - 1) {
      const int r = 6 * i + 3;
      const Eigen::Vector3d djerk = 24.0 * c.col(4) + 120.0 * c.col(5) * T;
      const Eigen::Vector3d dsnap = 120.0 * c.col(5);
      corr += g.row(r).dot(djerk.transpose());
      corr += g.row(r + 1).dot(dsnap.transpose());
      corr += g.row(r + 2).dot(dpos.transpose());
      corr += g.row(r + 3).dot(dpos.transpose());
      corr += g.row(r + 4).dot(dvel.transpose());
      corr += g.row(r + 5).dot(dacc.transpose());
    } else {
      const int r = 6 * m - 3;
      corr += g.row(r).dot(dpos.transpose());
      corr += g.row(r + 1).dot(dvel.transpose());
      corr += g.row(r + 2).dot(dacc.transpose());
    }
    grad_durations[i] -= corr;
  }
  return Status::kOk;
}

}  // namespace loong::trajectory
