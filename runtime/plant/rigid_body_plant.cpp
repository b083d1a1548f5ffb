#include "plant/rigid_body_plant.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace loong::plant {

namespace {
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

RigidBodyPlant::RigidBodyPlant(const models::QuadrotorParams& p, const PlantMismatch& m)
    : n_(p.n_rotors()), tau_(m.motor_time_constant) {
  if (n_ < 1) throw std::invalid_argument("RigidBodyPlant: airframe without rotors");
  if (!positive(m.mass_scale) || !positive(m.drag_scale) ||
      !(m.inertia_scale.array().isFinite().all() && (m.inertia_scale.array() > 0.0).all())) {
    throw std::invalid_argument("RigidBodyPlant: mismatch scales must be finite and > 0");
  }
  if (!(std::isfinite(tau_) && tau_ >= 0.0))
    throw std::invalid_argument("RigidBodyPlant: motor_time_constant must be finite and >= 0");
  mass_ = p.mass * m.mass_scale;
  gravity_ = p.gravity;
  // Scaled along the body axes: J' = S J S with S = diag(sqrt(scale)) keeps it SPD.
  const Eigen::Vector3d s = m.inertia_scale.cwiseSqrt();
  J_ = s.asDiagonal() * p.inertia * s.asDiagonal();
  J_inv_ = J_.inverse();
  drag_ = p.drag * m.drag_scale;
  arm_.resize(3, n_);
  yaw_torque_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const models::Rotor& r = p.rotors[static_cast<std::size_t>(i)];
    arm_.col(i) = r.position;
    // A clockwise rotor (seen from above) turns the body counter-clockwise: +c about z.
    yaw_torque_[i] = (r.spin == models::Spin::Clockwise ? 1.0 : -1.0) * r.torque_coeff;
  }
}

void RigidBodyPlant::derivative_with_motor_lag(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                               const Eigen::VectorXd& acting, Eigen::VectorXd& xdot,
                                               Eigen::VectorXd& acting_dot) const {
  if (x.size() != nx() || u.size() != nu() || acting.size() != n_)
    throw std::invalid_argument("RigidBodyPlant: state, input or thrust of the wrong size");
  xdot.resize(nx());
  acting_dot.resize(n_);
  const Eigen::Vector3d v = x.segment<3>(7), omega = x.segment<3>(10);
  // Rotation body -> world from q = (w, x, y, z) as the homogeneous quadratic form (equal to the
  // rotation for unit q; the generated model extends R(q) differently off the unit sphere).
  const double qw = x[3], qx = x[4], qy = x[5], qz = x[6];
  Eigen::Matrix3d R;
  R << qw * qw + qx * qx - qy * qy - qz * qz, 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy),
      2 * (qx * qy + qw * qz), qw * qw - qx * qx + qy * qy - qz * qz, 2 * (qy * qz - qw * qx),
      2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), qw * qw - qx * qx - qy * qy + qz * qz;

  // Newton: forces in the world frame.
  const double thrust = acting.sum();
  const Eigen::Vector3d force_body(0.0, 0.0, thrust);
  const Eigen::Vector3d v_body = R.transpose() * v;
  const Eigen::Vector3d drag_force = -mass_ * (R * (drag_.asDiagonal() * v_body));
  const Eigen::Vector3d accel =
      Eigen::Vector3d(0.0, 0.0, -gravity_) + (R * force_body + drag_force) / mass_;

  // Euler: moments about the centre of mass in the body frame.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < n_; ++i) {
    moment += arm_.col(i).cross(Eigen::Vector3d(0.0, 0.0, acting[i]));
    moment.z() += yaw_torque_[i] * acting[i];
  }
  const Eigen::Vector3d omega_dot = J_inv_ * (moment - omega.cross(J_ * omega));

  // Attitude: q' = 1/2 q ⊗ (0, omega), the Hamilton product written out.
  const Eigen::Quaterniond q(qw, qx, qy, qz), w(0.0, omega.x(), omega.y(), omega.z());
  const Eigen::Quaterniond qd = q * w;

  xdot.segment<3>(0) = v;
  xdot[3] = 0.5 * qd.w();
  xdot[4] = 0.5 * qd.x();
  xdot[5] = 0.5 * qd.y();
  xdot[6] = 0.5 * qd.z();
  xdot.segment<3>(7) = accel;
  xdot.segment<3>(10) = omega_dot;
  xdot.segment(13, n_) = u.head(n_);  // the commanded thrust follows df
  xdot[13 + n_] = x[14 + n_];         // theta' = v_theta
  xdot[14 + n_] = u[n_];              // v_theta' = dv_theta
  if (tau_ > 0.0) {
    acting_dot = (x.segment(13, n_) - acting) / tau_;
  } else {
    acting_dot = u.head(n_);
  }
}

void RigidBodyPlant::derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                Eigen::VectorXd& xdot) const {
  if (x.size() != nx()) throw std::invalid_argument("RigidBodyPlant: state of the wrong size");
  Eigen::VectorXd acting_dot;
  derivative_with_motor_lag(x, u, x.segment(13, n_), xdot, acting_dot);
}

}  // namespace loong::plant
