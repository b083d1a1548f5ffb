// Differential-flatness map of the quadrotor with linear rotor drag, from the flat outputs
// (velocity, acceleration, jerk of the position; yaw and yaw rate) to mass-normalised collective
// thrust, attitude and body rates.
//
// Model inverted (DESIGN.md):   v' = g + R e3 c - R D R^T v,   c = (sum f)/m,  D = diag(dx,dy,dz)
// i.e. drag is linear in the body-frame velocity relative to still air (no wind), acting along
// each body axis separately with a constant coefficient; thrust acts along body z only; the rotor
// speed dependence of drag is neglected. Following Faessler, Franchi and Scaramuzza
// ("Differential flatness of quadrotor dynamics subject to rotor drag", RA-L 2018), projecting
// the model on the body axes gives, with a_g := a - g (g = [0,0,-g0]):
//   x_B . (a_g + dx v) = 0,   y_B . (a_g + dy v) = 0,   c = z_B . (a_g + dz v).
// Choosing x_B orthogonal to y_C (heading axis [-sin yaw, cos yaw, 0]) and to alpha = a_g + dx v,
// then y_B orthogonal to x_B and beta = a_g + dy v solves both equations exactly (also for
// dx != dy). Body rates follow from R^T R' = [w]x, with R' obtained by differentiating the same
// normalised cross products (alpha' = j + dx a, beta' = j + dy a): exact, no small-angle or
// small-drag approximation. Singular when y_C is parallel to alpha or beta is parallel to x_B
// (e.g. free fall with no drag), reported as kFlatnessSingular.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "trajectory/status.hpp"

namespace loong::trajectory {

struct FlatOutput {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
  double yaw = 0.0;       // rad
  double yaw_rate = 0.0;  // rad/s
};

struct FlatState {
  double thrust = 0.0;       // mass-normalised collective thrust c = sum f / m [m/s^2]
  double thrust_rate = 0.0;  // dc/dt [m/s^3]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body to world, columns x_B y_B z_B
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // Hamilton, w >= 0
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();          // w in the body frame [rad/s]
};

class FlatnessMap {
 public:
  // drag: (dx, dy, dz) in 1/s (mass-normalised, as in DESIGN.md); gravity g0 > 0 in m/s^2.
  explicit FlatnessMap(const Eigen::Vector3d& drag = Eigen::Vector3d(0.3, 0.3, 0.5),
                       double gravity = 9.81);

  const Eigen::Vector3d& drag() const { return drag_; }
  double gravity() const { return gravity_; }

  Status compute(const FlatOutput& flat, FlatState* out) const;

  // Thrust c and tilt rate |z_B'| of the flat output for any yaw (flat.yaw and yaw_rate unused):
  // with dx == dy, z_B = alpha / |alpha| (alpha = a_g + dx v) whatever the heading, c = z_B .
  // (a_g + dz v) and |(w_x, w_y)| = |z_B'| = |alpha' - z_B (z_B . alpha')| / |alpha|. kOutOfRange
  // when dx != dy (the heading then tilts the thrust), kFlatnessSingular for |alpha| ~ 0.
  Status thrust_and_tilt_rate(const FlatOutput& flat, double* thrust, double* tilt_rate) const;

 private:
  Eigen::Vector3d drag_;
  double gravity_;
};

}  // namespace loong::trajectory
