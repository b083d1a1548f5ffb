#pragma once
// Body-rate PID of a flight-control unit's inner loop: torque = J (Kp e + Ki ∫e − Kd dw/dt)
// + w × J w, with e = w_sp − w. The derivative acts on the measured rate (no kick on setpoint
// steps); the gyroscopic term is feed-forward so that the loop is decoupled per axis.
#include <Eigen/Core>

namespace loong::plant {

struct RateGains {
  // Defaults for the default airframe (J = diag(0.050, 0.053, 0.062) kg m^2): roll/pitch time
  // constant 1/Kp = 50 ms, well clear of the 500 Hz loop; yaw slower because its torque
  // authority (c_tau = 0.02 m) is small.
  Eigen::Vector3d kp{20.0, 20.0, 8.0};            // 1/s
  Eigen::Vector3d ki{2.0, 2.0, 1.0};              // 1/s^2
  Eigen::Vector3d kd{0.0, 0.0, 0.0};              // dimensionless
  Eigen::Vector3d integral_limit{1.0, 1.0, 1.0};  // rad, anti-windup clamp on ∫e
};

class RateController {
 public:
  // Throws std::invalid_argument for negative gains, a non-positive period or a bad inertia.
  RateController(const RateGains& gains, const Eigen::Matrix3d& inertia, double period);

  void reset();
  // One inner-loop update with the measured rate; returns the body torque request (N m).
  Eigen::Vector3d update(const Eigen::Vector3d& rate_setpoint, const Eigen::Vector3d& rate);

 private:
  RateGains gains_;
  Eigen::Matrix3d inertia_;
  double period_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_rate_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
};

}  // namespace loong::plant
