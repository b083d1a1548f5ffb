#pragma once
// The quadrotor model of DESIGN.md in the symbolic engine: rigid body with rotor thrusts as
// states, progress variables for the MPCC. State (19) and input (5) layout:
//
//   x = [p(3), q(4) = (w, x, y, z), v(3), w(3), f(n_rotors), theta, v_theta]
//   u = [df(n_rotors), dv_theta]
//
//   p' = v,   q' = 1/2 q ⊗ [0, w],   v' = g + R(q) [0, 0, Σf]/m − R(q) D R(q)^T v,
//   w' = J^-1 (tau − w × J w),   f' = df,   theta' = v_theta,   v_theta' = dv_theta,
//
// with tau = Σ_i r_i × [0, 0, f_i] + s_i c_i f_i e_z (s_i = +1 for a clockwise rotor, whose
// reaction torque on the body is counter-clockwise, −1 for counter-clockwise).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "symbolic/function.hpp"

namespace loong::models {

enum class Spin { Clockwise, CounterClockwise };

struct Rotor {
  Eigen::Vector3d position;  // m, body frame (x forward, y left, z up)
  Spin spin = Spin::Clockwise;
  double thrust_min = 0.0;    // N
  double thrust_max = 0.0;    // N
  double torque_coeff = 0.0;  // m: yaw torque per unit thrust
};

struct QuadrotorParams {
  std::string name = "loong_default";
  double mass = 1.55;                                                           // kg
  Eigen::Matrix3d inertia = Eigen::Vector3d(0.050, 0.053, 0.062).asDiagonal();  // kg m^2
  Eigen::Vector3d drag{0.3, 0.3, 0.5};  // 1/s, body-frame linear drag coefficients
  double gravity = 9.81;                // m/s^2
  std::vector<Rotor> rotors;

  // The paper's platform (Table I): l = 0.1125 m X-quad, c_tau = 0.02, collective thrust limit
  // 33 m/s^2 split evenly over four rotors.
  static QuadrotorParams paper_default();

  int n_rotors() const { return static_cast<int>(rotors.size()); }
  int nx() const { return 3 + 4 + 3 + 3 + n_rotors() + 2; }
  int nu() const { return n_rotors() + 1; }
  // 3 x n_rotors map from rotor thrusts to body torque.
  Eigen::MatrixXd torque_map() const;
};

// Offsets of the state blocks.
struct StateLayout {
  int p = 0, q = 3, v = 7, w = 10, f = 13, theta, v_theta;
  explicit StateLayout(int n_rotors) : theta(13 + n_rotors), v_theta(14 + n_rotors) {}
};

struct QuadrotorModel {
  QuadrotorParams params;
  sym::Mat x, u;  // symbols
  sym::Mat xdot;  // continuous dynamics f(x, u)
};

QuadrotorModel build_quadrotor(const QuadrotorParams& params);
// The same with caller-given symbols for x (nx) and u (nu).
QuadrotorModel build_quadrotor(const QuadrotorParams& params, const sym::Mat& x, const sym::Mat& u);

// The continuous dynamics and its Jacobians as Functions named <prefix>_f, <prefix>_jac_x,
// <prefix>_jac_u (inputs x, u) and <prefix>_f_jac with all three outputs at once.
std::vector<sym::Function> model_functions(const QuadrotorModel& model, const std::string& prefix);

}  // namespace loong::models
