#pragma once
// An independent plant model (issue 16, item 6): the rigid-body quadrotor of DESIGN.md written
// with Eigen and Newton-Euler equations, apart from the symbolic model (generator/models): the
// same airframe parameters, none of its code. It is the yardstick the generated model is
// checked against, and with PlantMismatch a vehicle that differs from the controller's model.
//
// State and input in the MPCC layout of generator/models/quadrotor.hpp:
//   x = [p(3), q(4) = (w, x, y, z), v(3), omega(3), f(n), theta, v_theta], u = [df(n), dv_theta]
// Forces in the world frame: m v' = m g + R(q) (Σ f_i e_z) − m R D R^T v; moments in the body
// frame (Euler): J omega' = Σ r_i × (f_i e_z) + Σ s_i c_i f_i e_z − omega × J omega; attitude
// q' = 1/2 q ⊗ (0, omega). Motor lag (PlantMismatch::motor_time_constant): the f block is then
// the commanded thrust (what the controller's model calls f) and the thrusts acting on the body
// are a separate state that follows it, acting' = (f - acting) / tau.
#include <Eigen/Core>

#include "models/quadrotor.hpp"

namespace loong::plant {

// A vehicle that differs from the nominal airframe (1: as nominal).
struct PlantMismatch {
  double mass_scale = 1.0;
  Eigen::Vector3d inertia_scale = Eigen::Vector3d::Ones();  // per body axis
  double drag_scale = 1.0;
  double motor_time_constant = 0.0;  // s, first-order lag of the acting thrust (0: none)
};

class RigidBodyPlant {
 public:
  // Throws std::invalid_argument on non-positive or non-finite scales, a negative time constant
  // or an airframe without rotors.
  explicit RigidBodyPlant(const models::QuadrotorParams& nominal, const PlantMismatch& m = {});

  int nx() const { return 15 + n_; }
  int nu() const { return n_ + 1; }
  // x' = f(x, u) of the mismatched vehicle; the acting rotor thrusts are x's f block.
  void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot) const;
  // With motor lag: `acting` (n) are the thrusts that act on the body, x's f block is the
  // commanded thrust (the controller's state); acting' = (f_cmd − acting) / tau is written to
  // `acting_dot`. With tau = 0 acting must equal the f block and acting_dot is f' = df.
  void derivative_with_motor_lag(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                 const Eigen::VectorXd& acting, Eigen::VectorXd& xdot,
                                 Eigen::VectorXd& acting_dot) const;

  double mass() const { return mass_; }
  const Eigen::Matrix3d& inertia() const { return J_; }

 private:
  int n_;
  double mass_, gravity_;
  Eigen::Matrix3d J_, J_inv_;
  Eigen::Vector3d drag_;
  Eigen::Matrix3Xd arm_;        // rotor positions (body frame), 3 x n
  Eigen::VectorXd yaw_torque_;  // s_i c_i per rotor
  double tau_;
};

}  // namespace loong::plant
