#include "scenario/tracking_controller.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace loong::scenario {

TrackingController::TrackingController(const models::QuadrotorParams& params, TrackingConfig config)
    : params_(params), config_(std::move(config)) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("tracking controller: ") + name +
                                  " must be finite and > 0");
  };
  positive(config_.cruise_speed, "cruise_speed");
  positive(config_.accel, "accel");
  positive(config_.kp, "kp");
  positive(config_.kv, "kv");
  positive(config_.k_att, "k_att");
  positive(config_.body_rate_max.minCoeff(), "body_rate_max");
  double f_max = 0.0;
  for (const auto& r : params_.rotors) f_max += r.thrust_max;
  collective_max_ = f_max / params_.mass;
}

void TrackingController::reset(const Mission& mission, const Eigen::VectorXd& x0) {
  start_ = x0.segment<3>(0);
  const Eigen::Vector3d d = mission.goal - start_;
  length_ = d.norm();
  dir_ = length_ > 0.0 ? Eigen::Vector3d(d / length_) : Eigen::Vector3d::UnitX();
  yaw_ = mission.yaw;
  const double a = config_.accel;
  v_peak_ = std::min(config_.cruise_speed, std::sqrt(length_ * a));
  t_accel_ = v_peak_ / a;
  t_cruise_ = (length_ - v_peak_ * v_peak_ / a) / v_peak_;
  if (!(t_cruise_ > 0.0)) t_cruise_ = 0.0;
}

Eigen::Vector3d TrackingController::profile(double t) const {
  const double a = config_.accel, ta = t_accel_, tc = t_cruise_;
  if (t <= 0.0) return Eigen::Vector3d::Zero();
  if (t < ta) return {0.5 * a * t * t, a * t, a};
  const double s_a = 0.5 * a * ta * ta;
  if (t < ta + tc) return {s_a + v_peak_ * (t - ta), v_peak_, 0.0};
  const double tb = t - ta - tc;
  if (tb < ta) return {s_a + v_peak_ * tc + v_peak_ * tb - 0.5 * a * tb * tb, v_peak_ - a * tb, -a};
  return {length_, 0.0, 0.0};
}

void TrackingController::step(const ControllerInput& in, ControllerOutput& out) {
  const Eigen::VectorXd& x = *in.state;
  const Eigen::Vector3d p = x.segment<3>(0), v = x.segment<3>(7);
  const Eigen::Matrix3d R = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized().matrix();
  const Eigen::Vector3d s = profile(in.time);
  const Eigen::Vector3d p_ref = start_ + s[0] * dir_, v_ref = s[1] * dir_, a_ref = s[2] * dir_;

  const Eigen::Vector3d drag = R * params_.drag.asDiagonal() * R.transpose() * v;
  Eigen::Vector3d T = a_ref + config_.kp * (p_ref - p) + config_.kv * (v_ref - v) +
                      params_.gravity * Eigen::Vector3d::UnitZ() + drag;
  if (T.norm() < 1e-6) T = Eigen::Vector3d::UnitZ() * 1e-6;
  const Eigen::Vector3d z_d = T.normalized();
  const Eigen::Vector3d x_c(std::cos(yaw_), std::sin(yaw_), 0.0);
  Eigen::Vector3d y_d = z_d.cross(x_c);
  if (y_d.norm() < 1e-6) y_d = z_d.cross(Eigen::Vector3d::UnitX());  // heading along thrust
  y_d.normalize();
  Eigen::Matrix3d R_d;
  R_d.col(0) = y_d.cross(z_d);
  R_d.col(1) = y_d;
  R_d.col(2) = z_d;
  const Eigen::Matrix3d E = 0.5 * (R_d.transpose() * R - R.transpose() * R_d);
  const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));

  out.status = ControllerStatus::kOk;
  fcu::BodyRateSetpoint sp;
  sp.collective = params_.mass * std::clamp(T.dot(R.col(2)), 0.0, collective_max_);
  const Eigen::Vector3d w =
      (-config_.k_att * e_R).cwiseMax(-config_.body_rate_max).cwiseMin(config_.body_rate_max);
  sp.rate = {w.x(), w.y(), w.z()};
  out.setpoint = sp;
}

}  // namespace loong::scenario
