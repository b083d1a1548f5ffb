#include "trajectory/flatness_map.hpp"

#include <cmath>
#include <stdexcept>

namespace loong::trajectory {

namespace {

// Below this norm the cross products defining the body axes are treated as degenerate: the
// attitude (and its rate, which divides by this norm) would be dominated by round-off.
constexpr double kDegenerateNorm = 1e-9;

// u = w / |w| and its time derivative u' = (w' - u (u . w')) / |w|.
bool normalise_with_rate(const Eigen::Vector3d& w, const Eigen::Vector3d& w_dot, Eigen::Vector3d* u,
                         Eigen::Vector3d* u_dot) {
  const double n = w.norm();
  if (!(n > kDegenerateNorm)) return false;
  *u = w / n;
  *u_dot = (w_dot - *u * u->dot(w_dot)) / n;
  return true;
}

}  // namespace

FlatnessMap::FlatnessMap(const Eigen::Vector3d& drag, double gravity)
    : drag_(drag), gravity_(gravity) {
  if (!drag.allFinite() || (drag.array() < 0.0).any()) {
    throw std::invalid_argument("FlatnessMap: drag coefficients must be finite and >= 0");
  }
  if (!std::isfinite(gravity) || gravity <= 0.0) {
    throw std::invalid_argument("FlatnessMap: gravity must be finite and > 0");
  }
}

Status FlatnessMap::compute(const FlatOutput& flat, FlatState* out) const {
  const Eigen::Vector3d& v = flat.velocity;
  const Eigen::Vector3d& a = flat.acceleration;
  const Eigen::Vector3d& j = flat.jerk;
  if (!v.allFinite() || !a.allFinite() || !j.allFinite() || !std::isfinite(flat.yaw) ||
      !std::isfinite(flat.yaw_rate)) {
    return Status::kNonFiniteInput;
  }
  const Eigen::Vector3d a_g = a + Eigen::Vector3d(0.0, 0.0, gravity_);  // a - g

  const double cy = std::cos(flat.yaw), sy = std::sin(flat.yaw);
  const Eigen::Vector3d x_c(cy, sy, 0.0);
  const Eigen::Vector3d y_c(-sy, cy, 0.0);
  const Eigen::Vector3d y_c_dot = -flat.yaw_rate * x_c;

  const Eigen::Vector3d alpha = a_g + drag_.x() * v;
  const Eigen::Vector3d alpha_dot = j + drag_.x() * a;
  const Eigen::Vector3d beta = a_g + drag_.y() * v;
  const Eigen::Vector3d beta_dot = j + drag_.y() * a;

  Eigen::Vector3d x_b, x_b_dot, y_b, y_b_dot;
  if (!normalise_with_rate(y_c.cross(alpha), y_c_dot.cross(alpha) + y_c.cross(alpha_dot), &x_b,
                           &x_b_dot)) {
    return Status::kFlatnessSingular;
  }
  if (!normalise_with_rate(beta.cross(x_b), beta_dot.cross(x_b) + beta.cross(x_b_dot), &y_b,
                           &y_b_dot)) {
    return Status::kFlatnessSingular;
  }
  const Eigen::Vector3d z_b = x_b.cross(y_b);
  const Eigen::Vector3d z_b_dot = x_b_dot.cross(y_b) + x_b.cross(y_b_dot);

  out->rotation.col(0) = x_b;
  out->rotation.col(1) = y_b;
  out->rotation.col(2) = z_b;
  Eigen::Quaterniond q(out->rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  out->attitude = q;

  const Eigen::Vector3d gamma = a_g + drag_.z() * v;
  out->thrust = z_b.dot(gamma);
  out->thrust_rate = z_b_dot.dot(gamma) + z_b.dot(j + drag_.z() * a);

  // (R^T R')_{ij} = b_i . b_j' and R^T R' = [w]x.
  out->body_rates = Eigen::Vector3d(z_b.dot(y_b_dot), x_b.dot(z_b_dot), y_b.dot(x_b_dot));
  return Status::kOk;
}

Status FlatnessMap::thrust_and_tilt_rate(const FlatOutput& flat, double* thrust,
                                         double* tilt_rate) const {
  if (drag_.x() != drag_.y()) return Status::kOutOfRange;
  const Eigen::Vector3d& v = flat.velocity;
  const Eigen::Vector3d& a = flat.acceleration;
  if (!v.allFinite() || !a.allFinite() || !flat.jerk.allFinite()) return Status::kNonFiniteInput;
  const Eigen::Vector3d a_g = a + Eigen::Vector3d(0.0, 0.0, gravity_);
  Eigen::Vector3d z_b, z_b_dot;
  if (!normalise_with_rate(a_g + drag_.x() * v, flat.jerk + drag_.x() * a, &z_b, &z_b_dot)) {
    return Status::kFlatnessSingular;
  }
  *thrust = z_b.dot(a_g + drag_.z() * v);
  *tilt_rate = z_b_dot.norm();
  return Status::kOk;
}

}  // namespace loong::trajectory
