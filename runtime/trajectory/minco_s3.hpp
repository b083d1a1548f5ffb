// Minimum-jerk MINCO (s = 3): the unique piecewise quintic through M+1 waypoints with given
// durations that minimises the jerk energy sum_i int |p'''|^2 dt, subject to position,
// velocity and acceleration at both ends (Wang et al., "Geometrically constrained trajectory
// optimization for multicopters", 2022). Its optimality conditions are: each piece is a quintic,
// the curve passes the waypoints, and it is C^4 at every interior waypoint. Those 6M linear
// conditions form a banded system (bandwidth 6) solved here by an O(M) banded LU.
//
// Unknowns are ordered segment by segment, 6 monomial coefficients each (local time per segment).
// Rows, per interior junction i (between segment i and i+1): jerk continuity, snap continuity,
// waypoint position, then position, velocity and acceleration continuity; this order puts a
// structurally non-zero entry on the diagonal of every row.
#pragma once

#include <Eigen/Core>

#include "trajectory/banded_lu.hpp"
#include "trajectory/piecewise_quintic.hpp"
#include "trajectory/status.hpp"

namespace loong::trajectory {

class MincoS3 {
 public:
  // All storage for up to max_segments segments is reserved here; solve() never allocates.
  explicit MincoS3(int max_segments);

  int capacity() const { return max_segments_; }

  // waypoints: 3 x (M+1), first and last column are the boundary positions; durations: M.
  // v0, a0 / vf, af: velocity and acceleration at the start / end.
  Status solve(const Eigen::Ref<const Eigen::Matrix3Xd>& waypoints,
               const Eigen::Ref<const Eigen::VectorXd>& durations, const Eigen::Vector3d& v0,
               const Eigen::Vector3d& a0, const Eigen::Vector3d& vf, const Eigen::Vector3d& af);

  // The last successful solution (empty before the first one).
  const PiecewiseQuintic& trajectory() const { return traj_; }
  double jerk_energy() const { return traj_.jerk_energy(); }

  // Gradients of the jerk energy of the last solution w.r.t. the interior waypoints (3 x (M-1))
  // and the durations (M), by the adjoint of the MINCO system:
  //   dE/dq = G^T dRHS/dq,  dE/dT = dE/dT|_c - G^T (dA/dT) c,  with A^T G = dE/dc.
  Status energy_gradient(Eigen::Ref<Eigen::Matrix3Xd> grad_waypoints,
                         Eigen::Ref<Eigen::VectorXd> grad_durations);

 private:
  void fill_matrix(const Eigen::Ref<const Eigen::VectorXd>& durations);

  int max_segments_;
  BandedLU lu_;
  Eigen::MatrixXd rhs_;      // 6 M_max x 3, becomes the coefficients after the solve
  Eigen::MatrixXd adjoint_;  // 6 M_max x 3 scratch for the energy gradient
  PiecewiseQuintic traj_;
};

}  // namespace loong::trajectory
