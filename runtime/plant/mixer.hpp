#pragma once
// Control allocation: rotor thrusts for a desired collective thrust and body torque, using the
// pseudo-inverse of the airframe's allocation [Σf; tau] = M f, within per-rotor thrust limits.
//
// When the request is infeasible, priorities are (highest first): roll/pitch torque, collective
// thrust, yaw torque. Roll/pitch torque is kept whole if some collective makes it fit, else it is
// scaled down until it fits; then the largest feasible share of the yaw torque is added; finally
// the collective closest to the request that keeps every rotor in its limits is chosen. Attitude
// authority is what keeps a saturated quadrotor upright, hence roll/pitch first.
#include <Eigen/Core>

#include "models/quadrotor.hpp"

namespace loong::plant {

struct MixerOutput {
  Eigen::VectorXd thrusts;      // N, within limits
  double roll_pitch_scale = 1;  // share of the requested roll/pitch torque delivered
  double yaw_scale = 1;         // share of the requested yaw torque delivered
  double collective = 0;        // N, delivered Σf
};

class Mixer {
 public:
  // Throws std::invalid_argument if the allocation matrix is rank deficient or limits are bad.
  explicit Mixer(const models::QuadrotorParams& params);

  MixerOutput mix(double collective_thrust, const Eigen::Vector3d& torque) const;

  const Eigen::MatrixXd& allocation() const { return allocation_; }  // 4 x n: [Σf; tau]

 private:
  // Feasible collective interval [lo, hi] for thrusts = c * thrust_dir_ + r; lo > hi if none.
  void collectiveInterval(const Eigen::VectorXd& r, double& lo, double& hi) const;
  bool feasible(const Eigen::VectorXd& r) const;

  Eigen::MatrixXd allocation_;
  Eigen::MatrixXd pseudo_inverse_;  // n x 4
  Eigen::VectorXd thrust_dir_;      // pinv column 0: rotor thrusts per newton of collective
  Eigen::VectorXd f_min_, f_max_;
};

}  // namespace loong::plant
